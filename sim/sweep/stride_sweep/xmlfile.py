"""A small XML tree that remembers where each element is (file and line), for error messages.

xml.etree drops line numbers; expat reports them, so the tree is built from expat's callbacks.
"""
import os
import xml.parsers.expat
from dataclasses import dataclass, field


class SweepFileError(Exception):
    """A bad input file: the message names the file, the line, the element and what was expected."""

    def __init__(self, file, line, element, message):
        where = f"{file}:{line}" if line else file
        what = f" <{element}>" if element else ""
        super().__init__(f"{where}:{what} {message}")


@dataclass
class Element:
    tag: str
    attrs: dict
    file: str
    line: int
    children: list = field(default_factory=list)

    def error(self, message):
        return SweepFileError(self.file, self.line, self.tag, message)

    def check(self, attributes=(), children=()):
        """Refuses attributes and child elements this element does not know (a typo is not ignored)."""
        for name in self.attrs:
            if name not in attributes:
                known = ", ".join(attributes) or "none"
                raise self.error(f"unknown attribute '{name}' (expected: {known})")
        for child in self.children:
            if child.tag not in children:
                known = ", ".join(f"<{c}>" for c in children) or "none"
                raise child.error(f"unexpected element inside <{self.tag}> (expected: {known})")

    def text(self, name, default=None):
        value = self.attrs.get(name, default)
        if value is None:
            raise self.error(f"missing attribute '{name}'")
        return value

    def number(self, name, default=None, minimum=None, positive=False):
        raw = self.attrs.get(name)
        if raw is None:
            if default is None:
                raise self.error(f"missing attribute '{name}' (a number)")
            return default
        return self._to_number(name, raw, minimum, positive)

    def numbers(self, name, default=None, minimum=None, positive=False):
        raw = self.attrs.get(name)
        if raw is None:
            if default is None:
                raise self.error(f"missing attribute '{name}' (numbers separated by spaces)")
            return tuple(default)
        values = tuple(self._to_number(name, word, minimum, positive) for word in raw.split())
        if not values:
            raise self.error(f"attribute '{name}' is empty (expected numbers separated by spaces)")
        return values

    def integer(self, name, default=None, minimum=None):
        raw = self.attrs.get(name)
        if raw is None:
            if default is None:
                raise self.error(f"missing attribute '{name}' (an integer)")
            return default
        try:
            value = int(raw)
        except ValueError:
            raise self.error(f"attribute {name}=\"{raw}\" is not an integer") from None
        if minimum is not None and value < minimum:
            raise self.error(f"attribute {name}=\"{raw}\" must be at least {minimum}")
        return value

    def words(self, name, default=None):
        raw = self.attrs.get(name)
        if raw is None:
            if default is None:
                raise self.error(f"missing attribute '{name}' (names separated by spaces)")
            return tuple(default)
        values = tuple(raw.split())
        if not values:
            raise self.error(f"attribute '{name}' is empty (expected names separated by spaces)")
        return values

    def path(self, name):
        """A file named relative to the XML file that names it, made absolute; it must exist."""
        raw = self.text(name)
        resolved = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(self.file)), raw))
        if not os.path.isfile(resolved):
            raise self.error(f"attribute {name}=\"{raw}\": no such file ({resolved})")
        return resolved

    def only_child(self, tag, required=False):
        found = [c for c in self.children if c.tag == tag]
        if len(found) > 1:
            raise found[1].error(f"<{tag}> given twice inside <{self.tag}> (expected at most one)")
        if not found and required:
            raise self.error(f"missing element <{tag}>")
        return found[0] if found else None

    def _to_number(self, name, raw, minimum, positive):
        try:
            value = float(raw)
        except ValueError:
            raise self.error(f"attribute {name}=\"{raw}\" is not a number") from None
        if value != value or value in (float("inf"), float("-inf")):
            raise self.error(f"attribute {name}=\"{raw}\" is not a finite number")
        if positive and value <= 0:
            raise self.error(f"attribute {name}=\"{raw}\" must be positive")
        if minimum is not None and value < minimum:
            raise self.error(f"attribute {name}=\"{raw}\" must be at least {minimum}")
        return value


def read_xml(path):
    """Parses PATH into Elements; a missing or malformed file is a SweepFileError."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise SweepFileError(path, 0, None, f"cannot read the file ({e.strerror})") from None
    parser = xml.parsers.expat.ParserCreate()
    stack, roots = [], []

    def start(tag, attrs):
        element = Element(tag, dict(attrs), path, parser.CurrentLineNumber)
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def end(_tag):
        stack.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as e:
        message = xml.parsers.expat.ErrorString(e.code)
        raise SweepFileError(path, e.lineno, None, f"not well-formed XML ({message}, column {e.offset + 1})") from None
    return roots[0]
