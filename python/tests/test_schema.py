"""The JSON Schemas of ``cdts eval`` and ``cdts dynamics`` (``cdts.schema``, as ``cdts schema``
prints them): every example request in the book validates against its schema, and requests
the program refuses for their shape do not."""

import json
import os
import re

import pytest

import cdts

jsonschema = pytest.importorskip("jsonschema")

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLE = re.compile(r"echo '(\{.*?\})' \\\s*\|\s*cargo run --release -q -- (eval|dynamics)", re.S)


def examples():
    """The example requests of the book's chapters (docs/src) and the README."""
    book = os.path.join(ROOT, "docs", "src")
    paths = [os.path.join(ROOT, "README.md")] + [os.path.join(book, f) for f in sorted(os.listdir(book)) if f.endswith(".md")]
    text = "\n".join(open(p).read() for p in paths)
    return [(name, json.loads(body)) for body, name in EXAMPLE.findall(text)]


def validator(name):
    schema = json.loads(cdts.schema(name))["request"]
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_the_book_has_examples_of_both():
    assert {name for name, _ in examples()} == {"eval", "dynamics"}


@pytest.mark.parametrize("name, request_", examples(), ids=lambda x: x if isinstance(x, str) else "")
def test_every_book_example_request_validates(name, request_):
    validator(name).validate(request_)


def test_requests_of_the_wrong_shape_do_not_validate():
    eval_, dynamics = validator("eval"), validator("dynamics")
    for bad in [{}, {"configurations": [[0.0]], "colour": "red"}, {"configurations": "none"},
                {"configurations": [[0.0]], "bases": [{"translation": [0, 0, 0], "scale": 2}]}]:
        assert not eval_.is_valid(bad), bad
    for bad in [{}, {"samples": [{"v": [0.0]}]}, {"samples": [{"q": [0.0], "w": [0.0]}]}]:
        assert not dynamics.is_valid(bad), bad
    with pytest.raises(ValueError, match="no schema"):
        cdts.schema("view")
