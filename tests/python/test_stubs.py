"""The type stubs (python/hsri3d.pyi, beside the module in build/python) name what the module
has, class by class, and every public function and class has a docstring (help(), editors)."""

import ast
import pathlib

from conftest import SOURCE_DIR


def stub_names():
    tree = ast.parse((SOURCE_DIR / "python" / "hsri3d.pyi").read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body
                                  if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
            members[node.name] |= {n.target.id for n in node.body
                                   if isinstance(n, ast.AnnAssign)}
    return top, members


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_stubs_name_what_the_module_has(hsri3d):
    top, members = stub_names()
    module = {n for n in public(hsri3d) if callable(getattr(hsri3d, n))}
    assert top == module
    for name, names in members.items():
        cls = getattr(hsri3d, name)
        if name == "Error":  # an Exception: its attributes are set per instance
            e = hsri3d.Error("x")
            assert names <= public(e), names - public(e)
            continue
        assert names == public(cls), (name, names ^ public(cls))


def test_docstrings(hsri3d):
    for name in public(hsri3d):
        obj = getattr(hsri3d, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
    assert "until" in hsri3d.simulate.__doc__
    assert "deck" in hsri3d.run.__doc__


def test_stubs_are_beside_the_module(hsri3d):
    here = pathlib.Path(hsri3d.__file__).parent
    assert (here / "hsri3d.pyi").read_text() == (SOURCE_DIR / "python" / "hsri3d.pyi").read_text()
