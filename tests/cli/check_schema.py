#!/usr/bin/env python3
"""The JSON Schema accepts every example pattern and is itself a valid draft 2020-12 schema.

The schema checks structure only (types, required fields, enums); geometric rules (closed loops,
self-intersection, seam overlaps) are the validator's job, so invalid fixtures with structural errors
must be rejected here too, and the rest are out of the schema's reach."""
import json, pathlib, sys
import jsonschema

schema_path, patterns, invalid = map(pathlib.Path, sys.argv[1:4])
schema = json.loads(schema_path.read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failures = 0
for f in sorted(patterns.rglob("*.json")):
    errors = list(validator.iter_errors(json.loads(f.read_text())))
    if errors:
        failures += 1
        print(f"FAIL {f}: {errors[0].message} at {list(errors[0].absolute_path)}")
structural = ["wrong_type", "missing_field", "unknown_version", "bad_degree", "not_an_object", "absurd_fabric"]
for name in structural:
    if validator.is_valid(json.loads((invalid / f"{name}.json").read_text())):
        failures += 1
        print(f"FAIL {name}.json passes the schema but is structurally invalid")
sys.exit(1 if failures else 0)
