#!/usr/bin/env python3
"""The colour cast of each cell's frames against its photo-model, from achromatic_probe's CSV.

    build/release/bench/achromatic_probe SPEC.json No.2 No.6 No.11 > points.csv
    bench/achromatic_tint.py points.csv [THRESHOLD_DEG] > tint.md

One Markdown row per cloth x light x lux (every repeat pooled), over the model's S_in points:
the model image's mean RGB at the points, their circular mean hue (degrees) and mean chroma
(max - min of RGB, 0-255); the same for the frame's pixels at the truth; and the share of points
whose pixel hue lies within THRESHOLD_DEG (default 30, the paper's Eq. 3) of the point's own model
hue, i.e. the share that votes +2 at the truth. A near-neutral cloth's hue is the direction of a
chroma of a few units, so a cast of that size in the frames (a light whose colour differs from the
white balance's reference) turns it (docs/lab_fit.md, "The colour cast on the achromatic cloths").
Standard library only.
"""
import collections
import csv
import math
import sys


def hue_and_chroma(r, g, b):
    """HSV hue in degrees (0 for a grey, as OpenCV) and chroma max - min."""
    high, low = max(r, g, b), min(r, g, b)
    chroma = high - low
    if chroma == 0:
        return 0.0, 0.0
    if high == r:
        hue = 60 * (((g - b) / chroma) % 6)
    elif high == g:
        hue = 60 * ((b - r) / chroma + 2)
    else:
        hue = 60 * ((r - g) / chroma + 4)
    return hue, chroma


def circular_mean_deg(hues):
    x = sum(math.cos(math.radians(h)) for h in hues)
    y = sum(math.sin(math.radians(h)) for h in hues)
    return math.degrees(math.atan2(y, x)) % 360


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: achromatic_tint.py POINTS.csv [THRESHOLD_DEG] (POINTS.csv from bench/achromatic_probe)")
    threshold = float(sys.argv[2]) if len(sys.argv) == 3 else 30.0
    cells = collections.defaultdict(list)
    try:
        with open(sys.argv[1], newline="") as f:
            for row in csv.DictReader(f):
                if row["inner"] == "1":
                    cells[(row["cloth"], row["light"], int(row["lux"]))].append(row)
    except OSError as e:
        sys.exit(f"{sys.argv[1]}: cannot read: {e.strerror}")
    except (KeyError, ValueError) as e:
        sys.exit(f"{sys.argv[1]}: not achromatic_probe's CSV (column or value {e})")
    if not cells:
        sys.exit(f"{sys.argv[1]}: no S_in rows (is it achromatic_probe's output?)")
    print("| cloth | light | lux | points | model RGB | model hue | model chroma | frame RGB | frame hue "
          f"| frame chroma | within {threshold:g} deg |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")

    def order(key):
        cloth, light, lux = key
        return (int(cloth[3:]) if cloth[3:].isdigit() else cloth, light, lux)

    for key in sorted(cells, key=order):
        rows = cells[key]
        model_hues, pixel_hues, model_chroma, pixel_chroma = [], [], 0.0, 0.0
        model_rgb, pixel_rgb, within = [0.0] * 3, [0.0] * 3, 0
        for row in rows:
            m = [float(row["model_" + c]) for c in "rgb"]
            p = [float(row["pixel_" + c]) for c in "rgb"]
            mh, mc = hue_and_chroma(*m)
            ph, pc = hue_and_chroma(*p)
            model_hues.append(mh)
            pixel_hues.append(ph)
            model_chroma += mc
            pixel_chroma += pc
            d = abs(mh - ph) % 360
            within += min(d, 360 - d) <= threshold
            for i in range(3):
                model_rgb[i] += m[i]
                pixel_rgb[i] += p[i]
        n = len(rows)
        rgb = lambda v: "/".join(f"{c / n:.0f}" for c in v)
        print(f"| {key[0]} | {key[1]} | {key[2]} | {n} | {rgb(model_rgb)} | {circular_mean_deg(model_hues):.0f} "
              f"| {model_chroma / n:.1f} | {rgb(pixel_rgb)} | {circular_mean_deg(pixel_hues):.0f} "
              f"| {pixel_chroma / n:.1f} | {within / n:.2f} |")


if __name__ == "__main__":
    main()
