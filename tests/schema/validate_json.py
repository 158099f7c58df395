#!/usr/bin/env python3
"""Validates JSON files against a JSON Schema with Python's jsonschema (an
independent validator: it shares no code with capmesh's own reader).
Usage: validate_json.py SCHEMA FILE..."""
import json
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("validate_json.py: Python's jsonschema is missing (Debian: python3-jsonschema)")

schema_path, *files = sys.argv[1:]
with open(schema_path) as f:
    schema = json.load(f)
validator_class = jsonschema.validators.validator_for(schema)
validator_class.check_schema(schema)
validator = validator_class(schema)
failures = 0
for path in files:
    with open(path) as f:
        doc = json.load(f)
    errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))
    for e in errors[:5]:
        pointer = "/" + "/".join(str(p) for p in e.absolute_path)
        print(f"{path}: {pointer}: {e.message}")
    failures += bool(errors)
    if not errors:
        print(f"{path}: valid")
sys.exit(1 if failures else 0)
