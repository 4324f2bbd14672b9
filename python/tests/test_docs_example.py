"""docs/python.md shows python/examples/walk.py verbatim (tests/install/run.sh runs it)."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "walk.py")
DOC = os.path.join(HERE, "..", "..", "docs", "python.md")


def test_docs_show_the_example():
    doc = open(DOC).read()
    assert "```python\n" + open(EXAMPLE).read() + "```" in doc

