#!/usr/bin/env bash
# The report of the smoke run renders in headless Chromium with every image loaded (issue 5), and
# the check really fails when a figure is missing or broken (a damaged copy must be rejected).
# Usage: html_render_test.sh PHOTOMODEL SOURCE_DIR OUT_DIR
# OUT_DIR keeps the run, the report and the screenshots for people to look at (screenshot.png).
# Exit 77 (skipped) only when chromium, chromium-driver or python3-selenium is absent.
set -euo pipefail
pm=$1 src=$2 out=$3
check="$src/tests/reports/html_render_check.py"

[ -x /usr/bin/chromium ] || { echo "SKIP: /usr/bin/chromium not found (apt-get install chromium)"; exit 77; }
[ -x /usr/bin/chromedriver ] || { echo "SKIP: no chromedriver (apt-get install chromium-driver)"; exit 77; }
/usr/bin/python3 -c 'import selenium' 2>/dev/null ||
  { echo "SKIP: python3-selenium is not installed (apt-get install python3-selenium)"; exit 77; }

rm -rf "$out"
mkdir -p "$out"
"$pm" run "$src/experiments/smoke.json" --out "$out/run" 2>"$out/run.log"
"$pm" report "$out/run" >/dev/null
/usr/bin/python3 "$check" "$out/run/report/index.html" "$out/screenshot.png"
[ -s "$out/screenshot.png" ] || { echo "FAIL: no screenshot written"; exit 1; }

# The check must catch a figure that is not a PNG and one that is gone.
cp -r "$out/run/report" "$out/damaged"
mapfile -t pngs < <(cd "$out/damaged/figures" && ls -- *.png | sort)
[ ${#pngs[@]} -ge 2 ] || { echo "FAIL: the report has fewer than 2 figures"; exit 1; }
echo "not a PNG" >"$out/damaged/figures/${pngs[0]}"
rm "$out/damaged/figures/${pngs[1]}"
if /usr/bin/python3 "$check" "$out/damaged/index.html" "$out/damaged_screenshot.png" \
    >"$out/damaged.log"; then
  echo "FAIL: the damaged report (${pngs[0]} overwritten, ${pngs[1]} removed) passed the check"
  exit 1
fi
for name in "${pngs[0]}" "${pngs[1]}"; do
  grep -q "image figures/$name: not loaded" "$out/damaged.log" ||
    { echo "FAIL: the check did not name figures/$name"; cat "$out/damaged.log"; exit 1; }
done

# ... and a table wider than the page: a row of 40 long cells that may not wrap.
cp -r "$out/run/report" "$out/wide"
wide_row="<tr>$(for i in $(seq 40); do printf '<td>wide_table_cell_%02d_unbreakable</td>' "$i"; done)</tr>"
sed -i "0,/<\/section>/s|</section>|<table id=\"too_wide\" style=\"white-space: nowrap\">$wide_row</table></section>|" \
  "$out/wide/index.html"
if /usr/bin/python3 "$check" "$out/wide/index.html" "$out/wide_screenshot.png" >"$out/wide.log"; then
  echo "FAIL: a report with a table wider than the page passed the check"
  exit 1
fi
grep -q "table too_wide: .* wider than the page" "$out/wide.log" ||
  { echo "FAIL: the check did not name the wide table"; cat "$out/wide.log"; exit 1; }
echo "ok: every image of the report loaded, no table is wider than the page; the damaged and the"
echo "    too-wide copies were rejected naming the figures and the table"
