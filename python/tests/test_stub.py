"""The type stub describes the module as it is: the same names, the same members of each class."""
import ast
import enum
import pathlib

import crplan

STUB = pathlib.Path(__file__).resolve().parents[1] / "crplan" / "__init__.pyi"


def stub_names():
    tree = ast.parse(STUB.read_text())
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    # A class's methods and properties, an enumeration's members.
    classes = {n.name: {m.name for m in n.body if isinstance(m, ast.FunctionDef) and not m.name.startswith("_")} |
               {t.id for m in n.body if isinstance(m, ast.Assign) for t in m.targets if isinstance(t, ast.Name)}
               for n in tree.body if isinstance(n, ast.ClassDef)}
    return functions, classes


def stub_enum_values(name):
    tree = ast.parse(STUB.read_text())
    (node,) = [n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == name]
    return {m.targets[0].id: ast.literal_eval(m.value) for m in node.body if isinstance(m, ast.Assign)}


def test_stub_lists_every_public_name():
    functions, classes = stub_names()
    assert functions | set(classes) == set(crplan.__all__)


def test_stub_lists_every_class_member():
    _, classes = stub_names()
    for name, members in classes.items():
        item = getattr(crplan, name)
        public = set(item.__members__) if issubclass(item, enum.Enum) else {m for m in dir(item) if not m.startswith("_")}
        assert members == public, name


def test_stub_enumerations_have_the_module_values():
    assert stub_enum_values("PlannerStatus") == {s.name: s.value for s in crplan.PlannerStatus}


def test_everything_has_a_docstring():
    for name in crplan.__all__:
        item = getattr(crplan, name)
        assert item.__doc__, name
        if isinstance(item, type) and not issubclass(item, enum.Enum):
            for member in dir(item):
                if not member.startswith("_") or member == "__len__":
                    assert getattr(item, member).__doc__, name + "." + member
