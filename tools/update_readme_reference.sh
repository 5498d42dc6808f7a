#!/usr/bin/env bash
# Regenerates the scene reference in README.md (between the scene-reference markers) from the
# parameter lists in the code: `blast scene-help --markdown`. A test (readme.scene_reference)
# fails when the README is out of date.
set -euo pipefail
cd "$(dirname "$0")/.."
blast=${1:-build/tools/blast}
reference=$("$blast" scene-help --markdown)
python3 - "$reference" <<'PY'
import sys, re
reference = sys.argv[1].rstrip("\n")
text = open("README.md").read()
begin, end = "<!-- scene-reference:begin -->", "<!-- scene-reference:end -->"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open("README.md", "w").write(head + begin + "\n" + reference + "\n" + end + tail)
PY
