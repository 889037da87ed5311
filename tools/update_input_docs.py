#!/usr/bin/env python3
"""Write the case file's key tables into docs/input.md from the schema (lib/io/case_schema.cpp).

    tools/update_input_docs.py [path/to/uwx]        (default: build/app/uwx)

`uwx --keys` prints every section's table between its markers, `<!-- keys: SECTION -->` and
`<!-- /keys -->`; each such block in docs/input.md is replaced by the schema's. A section that
docs/input.md does not have yet is reported (add its two marker lines where it belongs and run
this again). tests/unit/io/case_schema_test.cpp fails while the docs and the schema differ.
"""
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
uwx = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "app" / "uwx")
tables = subprocess.run([uwx, "--keys"], check=True, capture_output=True, text=True).stdout
block = re.compile(r"<!-- keys: (\S+) -->\n(.*?)<!-- /keys -->", re.S)
schema = {m.group(1): m.group(0) for m in block.finditer(tables)}

doc_path = root / "docs" / "input.md"
doc = doc_path.read_text()
seen = set()


def replace(m):
    seen.add(m.group(1))
    if m.group(1) not in schema:
        sys.exit(f"docs/input.md has a table of {m.group(1)}, which the schema does not")
    return schema[m.group(1)]


doc = block.sub(replace, doc)
doc_path.write_text(doc)
missing = [s for s in schema if s not in seen]
for s in missing:
    print(f"docs/input.md has no markers for the section {s}", file=sys.stderr)
print(f"docs/input.md: {len(seen)} key tables written")
sys.exit(1 if missing else 0)
