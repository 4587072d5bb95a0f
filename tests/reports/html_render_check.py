#!/usr/bin/python3
"""Opens a report's index.html in headless Chromium (Debian's chromium + chromium-driver, driven by
python3-selenium) in a 1400 px wide window and checks that every <img> loaded and decoded, that
every local link (figures' SVG, data and script, tables' CSV) names an existing file, and that no
table is wider than the page's text column (nobody should have to scroll a table sideways). Saves
a screenshot of the whole page (its first 30000 px for longer pages).

Usage: html_render_check.py INDEX_HTML SCREENSHOT_PNG
Exit 0: all images loaded; 1: an image is missing or broken, or a link is dangling (each named);
77: chromium, chromedriver or selenium is absent (ctest's SKIP_RETURN_CODE).
"""
import base64
import os
import shutil
import sys
import tempfile
import urllib.parse

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"

# On these machines Chromium hangs on network lookups without these switches.
CHROMIUM_SWITCHES = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--window-size=1400,1000",
]

# Reads, for every image, whether the browser finished fetching it and could decode it.
IMAGES_JS = """
return Array.from(document.images).map(img => ({
  src: img.getAttribute('src'), complete: img.complete, width: img.naturalWidth,
  height: img.naturalHeight}));
"""


# Every table wider than the element that holds it (the page's text column).
WIDE_TABLES_JS = """
return Array.from(document.querySelectorAll('table')).map(t => ({
  id: t.id, width: t.getBoundingClientRect().width,
  column: t.closest('section, body').getBoundingClientRect().width}))
  .filter(t => t.width > t.column + 0.5);
"""


def skip(why):
    print("SKIP: " + why)
    sys.exit(77)


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    index_html, screenshot = os.path.abspath(sys.argv[1]), sys.argv[2]
    for path, package in ((CHROMIUM, "chromium"), (CHROMEDRIVER, "chromium-driver")):
        if not os.access(path, os.X_OK):
            skip(f"{path} not found (apt-get install {package})")
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        skip("python3-selenium is not installed (apt-get install python3-selenium)")
    if not os.path.isfile(index_html):
        print(f"FAIL: {index_html}: no such file")
        return 1

    profile = tempfile.mkdtemp(prefix="photomodel_chromium_")  # a fresh, empty profile each time
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for switch in CHROMIUM_SWITCHES + ["--user-data-dir=" + profile]:
        options.add_argument(switch)
    driver = webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=options)
    problems = []
    try:
        driver.set_page_load_timeout(60)
        driver.get("file://" + urllib.parse.quote(index_html))  # returns after the load event
        images = driver.execute_script(IMAGES_JS)
        wide_tables = driver.execute_script(WIDE_TABLES_JS)
        links = driver.execute_script(
            "return Array.from(document.querySelectorAll('a[href]')).map(a => "
            "a.getAttribute('href'));")
        title = driver.title
        # The whole page in one picture: Chromium captures beyond the viewport on request.
        metrics = driver.execute_cdp_cmd("Page.getLayoutMetrics", {})
        size = metrics["cssContentSize"]
        shot = driver.execute_cdp_cmd("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": {"x": 0, "y": 0, "width": size["width"],
                     "height": min(size["height"], 30000), "scale": 1}})
        with open(screenshot, "wb") as out:
            out.write(base64.b64decode(shot["data"]))
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)

    if not images:
        problems.append("the page has no <img> at all (expected the report's figures)")
    for img in images:
        if not img["complete"] or img["width"] == 0 or img["height"] == 0:
            problems.append(f"image {img['src']}: not loaded or not decodable "
                            f"(complete={img['complete']}, {img['width']}x{img['height']} px)")
    for t in wide_tables:
        problems.append(f"table {t['id']}: {t['width']:.0f} px wide, wider than the page's "
                        f"{t['column']:.0f} px text column at a 1400 px window")
    base = os.path.dirname(index_html)
    for href in links:
        parsed = urllib.parse.urlparse(href)
        if parsed.scheme or parsed.netloc or not parsed.path:
            continue  # in-page anchors and external links are not files of the report
        target = os.path.join(base, urllib.parse.unquote(parsed.path))
        if not os.path.isfile(target):
            problems.append(f"link {href}: {target} does not exist")
    print(f"{index_html}: title \"{title}\", {len(images)} images, {len(links)} links; "
          f"screenshot {screenshot} ({size['width']:.0f}x{size['height']:.0f} px page)")
    for p in problems:
        print("FAIL: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
