#!/usr/bin/env bash
# The reviewer's report in a real browser: headless Chromium loads the page written for the
# bundled hand pair together with a rates, an audit and an experiment run, and the test checks
# that it renders with no console message, that the results table and drawn SVG plots are in
# the rendered DOM, and that a screenshot of the page's top shows the verified banner and the
# table. A page with a console error must be caught by the same check. The same report as
# `--out report.pdf` (printed by this Chromium) must be a PDF with pages, drawn text, the
# pair's name in its title, and the report's self-hash comment.
# Usage: report_browser.sh TTQL_CERTIFY SOURCE_DIR [--screenshot-to FILE.png]
set -euo pipefail
tool=$1 src=$2
shot_to=
[[ ${3:-} == --screenshot-to ]] && shot_to=$4
command -v chromium >/dev/null || { echo "report_browser: chromium not found (run scripts/setup.sh)" >&2; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ttql-browser-XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# chromium DOM|SCREENSHOT URL OUT: one headless load with a fresh profile; console messages go
# to $tmp/console.log.
browse() {
  local what=$1 url=$2 out=$3 profile
  profile=$(mktemp -d "$tmp/profile-XXXXXX")
  local args=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
              --disable-component-update --disable-sync --user-data-dir="$profile" --enable-logging=stderr --v=0
              --window-size=1280,"${height:-1600}" --hide-scrollbars)
  if [[ $what == dom ]]; then chromium "${args[@]}" --dump-dom "$url" >"$out" 2>"$tmp/stderr"
  else chromium "${args[@]}" --screenshot="$out" "$url" >/dev/null 2>"$tmp/stderr"; fi
  grep 'CONSOLE' "$tmp/stderr" >>"$tmp/console.log" || true
}

# The negative control: the console check must see an error when there is one.
printf '<!DOCTYPE html><html><body><script>console.error("control")</script></body></html>' >"$tmp/control.html"
: >"$tmp/console.log"
browse dom "file://$tmp/control.html" "$tmp/control.dom"
grep -q '"control"' "$tmp/console.log" || { echo "report_browser: the console check sees nothing (chromium's logging changed?)" >&2; exit 1; }

if [[ -z $shot_to ]]; then  # the full report; --screenshot-to makes the docs picture of the hand pair alone
  "$tool" rates --gamma-beta 1/4,1/2 --n 1..30,100,1000 --lemma2 2:2,1:10 --out "$tmp/rates" -q >/dev/null
  "$tool" audit "$src/examples/hand-pair.json" --runs 20 --n 1,2,5 --rule ttql --out "$tmp/audit" -q >/dev/null
  printf '%s' '{"format": "ttql-experiment/1", "steps": 30, "seed": 1, "step_size": "analysis", "q0": "0",
    "target": {"seed": 1, "states": 6, "actions": 3, "gamma": "0.9"},
    "panels": [{"id": "a", "title": "gamma differs", "differ": "gamma", "distances": ["0.01", "0.1"]}]}' >"$tmp/experiment.json"
  "$tool" experiment --config "$tmp/experiment.json" --no-plots --out "$tmp/experiment" -q >/dev/null
  extra=("$tmp/rates" "$tmp/audit" "$tmp/experiment")
else
  extra=()
fi
(cd "$src" && "$tool" report certs/hand-pair "${extra[@]}" --mdp examples/hand-pair.json --out "$tmp/report.html")

# Self-contained: nothing to fetch, nothing to run.
if grep -nE '<script|<link|<iframe|<img|src=|url\(|https?://[^"]*"[^>]*(src|href)' "$tmp/report.html" | grep -v 'xmlns="http://www.w3.org/2000/svg"'; then
  echo "report_browser: the page refers to something outside itself" >&2; exit 1
fi

: >"$tmp/console.log"
browse dom "file://$tmp/report.html" "$tmp/report.dom"
# The test looks at the page's top; the docs picture (--screenshot-to) is the whole page.
height=$([[ -n $shot_to ]] && echo 5100 || echo 900) browse screenshot "file://$tmp/report.html" "$tmp/report.png"
if [[ -s $tmp/console.log ]]; then echo "report_browser: console messages:" >&2; cat "$tmp/console.log" >&2; exit 1; fi
grep -q '<table id="results-table">' "$tmp/report.dom" || { echo "report_browser: no results table in the DOM" >&2; exit 1; }
grep -q 'Theorem 3 (middle form)' "$tmp/report.dom" || { echo "report_browser: the table lacks Theorem 3" >&2; exit 1; }
svgs=$(grep -c '<svg ' "$tmp/report.dom" || true)
drawn=$(grep -cE '<path d="M[0-9.]+ [0-9.]+L' "$tmp/report.dom" || true)
((svgs >= 1 && drawn >= 1)) || { echo "report_browser: no drawn SVG plot in the DOM ($svgs svg, $drawn lines)" >&2; exit 1; }

# The screenshot of the page's top shows it: decode the PNG (stdlib only) and look for the
# verified banner's green and the results table's header grey.
/usr/bin/python3 - "$tmp/report.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
pos, idat, width, height = 8, b'', 0, 0
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b'IHDR':
        width, height, depth, ctype = struct.unpack('>IIBB', body[:10])
        assert depth == 8 and ctype in (2, 6), 'unexpected PNG type'
        bpp = 3 if ctype == 2 else 4
    elif kind == b'IDAT':
        idat += body
    pos += 12 + n
raw, stride, prev, colours = zlib.decompress(idat), width * bpp, bytearray(width * bpp), {}
for y in range(height):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b, c = prev[i], prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    for x in range(0, stride, bpp):
        key = tuple(line[x:x + 3])
        colours[key] = colours.get(key, 0) + 1
    prev = line
def near(rgb, tol=12):
    return sum(n for k, n in colours.items() if all(abs(k[i] - rgb[i]) <= tol for i in range(3)))
banner, header = near((0xe5, 0xf5, 0xe5), 3), near((0xf0, 0xf0, 0xf0), 2)
print(f'report_browser: screenshot {width}x{height}: {banner} banner pixels, {header} table-header pixels')
assert banner > 1000, 'the verified banner is not visible'
assert header > 1000, 'no table header is visible'
PY
if [[ -n $shot_to ]]; then cp "$tmp/report.png" "$shot_to"; exit 0; fi

# The PDF: the same page printed by Chromium. Its text is in compressed streams of glyph ids, so
# the check is structural (stdlib only): the header, the pages, text drawn in the page streams,
# the title naming the pair, and the self-hash comment after %%EOF.
(cd "$src" && "$tool" report certs/hand-pair "${extra[@]}" --mdp examples/hand-pair.json --out "$tmp/report.pdf" 2>"$tmp/pdf.err") ||
  { echo "report_browser: report --out report.pdf failed:" >&2; cat "$tmp/pdf.err" >&2; exit 1; }
/usr/bin/python3 - "$tmp/report.pdf" <<'PY'
import re, sys, zlib
data = open(sys.argv[1], 'rb').read()
assert data.startswith(b'%PDF-'), 'not a PDF: ' + repr(data[:16])
pages = len(re.findall(rb'/Type\s*/Page[^s]', data))
assert pages >= 2, f'{pages} page(s): the report is longer than one page'
title = re.search(rb'/Title\s*\((.*?)\)\s*/', data, re.S)
assert title and b'hand-pair' in title.group(1), 'the PDF title does not name the pair: ' + repr(title and title.group(1))
drawn = 0
for m in re.finditer(rb'stream\r?\n', data):
    try:
        body = zlib.decompressobj().decompress(data[m.end():m.end() + 4_000_000])
    except zlib.error:
        continue
    drawn += len(re.findall(rb'\bT[Jj]\b', body))
assert drawn > 100, f'only {drawn} text-showing operators in the page streams'
assert re.search(rb'%%EOF\s*%ttql-certify report sha256=[0-9a-f]{64}\n$', data), 'no self-hash comment after %%EOF'
print(f'report_browser: PDF of {len(data)} bytes, {pages} pages, {drawn} text runs, title {title.group(1).decode()!r}')
PY
echo "report_browser: the report renders in Chromium with no console message; table and plots visible"
