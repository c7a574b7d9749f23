"""The type stub describes the module as it is: the same names, the same members of each class."""
import ast
import pathlib

import crplan

STUB = pathlib.Path(__file__).resolve().parents[1] / "crplan" / "__init__.pyi"


def stub_names():
    tree = ast.parse(STUB.read_text())
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: {m.name for m in n.body if isinstance(m, ast.FunctionDef) and not m.name.startswith("_")}
               for n in tree.body if isinstance(n, ast.ClassDef)}
    return functions, classes


def test_stub_lists_every_public_name():
    functions, classes = stub_names()
    assert functions | set(classes) == set(crplan.__all__)


def test_stub_lists_every_class_member():
    _, classes = stub_names()
    for name, members in classes.items():
        public = {m for m in dir(getattr(crplan, name)) if not m.startswith("_")}
        assert members == public, name


def test_everything_has_a_docstring():
    for name in crplan.__all__:
        item = getattr(crplan, name)
        assert item.__doc__, name
        if isinstance(item, type):
            for member in dir(item):
                if not member.startswith("_") or member == "__len__":
                    assert getattr(item, member).__doc__, name + "." + member
