#!/usr/bin/env python3
"""The hand-written mirrors of epcontact.h, checked against the header itself.

The C header is the one definition of the ABI's numbers and structs. Three places copy parts of it by hand because
they cannot include it: the ctypes reference of the binding tests (tests/python/c_reference.py), the ctypes layer of
the benchmark report (bench/epc_ctypes.py) and the dlopen-only Fortran module of examples/user_subroutine
(epcontact_dl.f90). This check parses the header and requires of each mirror:
  - every EPC_* integer constant it defines has the header's value;
  - every struct it mirrors has the header's fields, in the header's order, with the same scalar sizes and array
    lengths (ctypes and bind(C) then lay them out by the same C rules; tests/abi/fortran_mirror_layout measures the
    Fortran offsets). The Fortran function table may be a prefix (entries are only ever appended).
With the library, the law lists that follow the core's registry (core/include/epcontact/core/laws.hpp) are checked
against the compiled catalogue (epc_law_count / epc_law_info_get): the header has EPC_LAW_<NAME> = id for every
registered law and no other EPC_LAW_*, and the README's law table has one row per law with its state size.
(The fortran/ layers have their own complete check against the header, tests/fortran/check_header_mirror.cmake; the
C++ core's enums are tied by static_assert in capi/src/constants.cpp.)
Usage: check_mirrors.py <repository root> [libepcontact.so]
"""
import ctypes
import importlib.util
import re
import sys
from pathlib import Path

C_SIZES = {"int32_t": 4, "int64_t": 8, "double": 8}
POINTER = "pointer"


def strip_comments(text):
    return re.sub(r"/\*.*?\*/", "", text, flags=re.S)


def header_constants(header):
    return {m.group(1): int(m.group(2))
            for m in re.finditer(r"^#define (EPC_[A-Z0-9_]+) \(?(-?[0-9]+)\)?[ \t]*$", strip_comments(header), flags=re.M)}


def header_structs(header, constants):
    """{struct name: [(field, kind, count)]}, kind a byte size, POINTER or a struct name."""
    structs = {}
    for m in re.finditer(r"typedef struct (epc_[a-z0-9_]+) \{(.*?)\} \1;", strip_comments(header), flags=re.S):
        fields = []
        for declaration in m.group(2).split(";"):
            declaration = " ".join(declaration.split())
            if not declaration:
                continue
            function = re.match(r".*\(\*(\w+)\)\(.*\)$", declaration)
            if function:
                fields.append((function.group(1), POINTER, 1))
                continue
            d = re.match(r"(?:const )?(\w+)\s*(\*?)\s*(\w+)(?:\[(\w+)\])?$", declaration)
            if not d:
                raise SystemExit(f"cannot parse field of {m.group(1)}: {declaration!r}")
            ctype, star, name, length = d.groups()
            count = int(constants.get(length, length)) if length else 1
            kind = POINTER if star else C_SIZES.get(ctype, ctype)
            fields.append((name, kind, count))
        structs[m.group(1)] = fields
    return structs


def load_module(path):
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def ctypes_kind(ctype, class_to_struct):
    count = 1
    if issubclass(ctype, ctypes.Array):
        count, ctype = ctype._length_, ctype._type_
    if issubclass(ctype, ctypes.Structure):
        return class_to_struct.get(ctype.__name__, ctype.__name__), count
    if issubclass(ctype, (ctypes._Pointer, ctypes.c_char_p, ctypes.c_void_p)) or ctype.__name__.startswith("CFUNCTYPE"):
        return POINTER, count
    return ctypes.sizeof(ctype), count


def check_ctypes(path, constants, structs, failures):
    module = load_module(path)
    for name, value in vars(module).items():
        if name.startswith("EPC_") and isinstance(value, int) and constants.get(name) != value:
            failures.append(f"{path}: {name} = {value}, header: {constants.get(name, 'no such constant')}")
    classes = {cls.__name__: cls for cls in vars(module).values()
               if isinstance(cls, type) and issubclass(cls, ctypes.Structure) and cls is not ctypes.Structure}
    # A class mirrors the header struct whose snake-case name it carries (LawConfig -> epc_law_config).
    class_to_struct = {name: "epc_" + re.sub(r"(?<!^)([A-Z])", r"_\1", name).lower() for name in classes}
    mirrored = 0
    for name, cls in classes.items():
        struct = class_to_struct[name]
        if struct not in structs:
            continue  # a helper of the mirror's own (e.g. a padded wrapper), not a header struct
        mirrored += 1
        fields = [(field, *ctypes_kind(ctype, class_to_struct)) for field, ctype in cls._fields_]
        if fields != structs[struct]:
            failures.append(f"{path}: {name} differs from {struct}:\n  mirror {fields}\n  header {structs[struct]}")
    if mirrored == 0:
        failures.append(f"{path}: no struct of the header found")
    return mirrored


FORTRAN_KINDS = {"real(c_double)": 8, "integer(c_int64_t)": 8, "integer(c_int32_t)": 4, "type(c_ptr)": POINTER,
                 "type(c_funptr)": POINTER}


def check_fortran(path, constants, structs, failures):
    text = path.read_text()
    fortran_constants = {name.upper(): int(value) for name, value in
                         re.findall(r"parameter :: (EPC_\w+) = (-?\d+)", text, flags=re.I)}
    for name, value in fortran_constants.items():
        header_name = "EPC_ABI_VERSION" if name == "EPC_ABI_VERSION_NUMBER" else name
        if constants.get(header_name) != value:
            failures.append(f"{path}: {name} = {value}, header: {constants.get(header_name, 'no such constant')}")
    mirrored = 0
    for name, body in re.findall(r"type, bind\(C\) :: (epc_\w+)\n(.*?)end type", text, flags=re.S | re.I):
        fields = []
        for line in body.splitlines():
            line = line.split("!")[0].strip()
            if "::" not in line:
                continue
            kind_text, names = (part.strip() for part in line.split("::"))
            kind = FORTRAN_KINDS.get(kind_text.lower())
            if kind is None:
                kind = re.fullmatch(r"type\((\w+)\)", kind_text, flags=re.I).group(1)
            for entry in names.split(","):
                e = re.fullmatch(r"(\w+)(?:\((\w+)\))?", entry.strip())
                length = e.group(2)
                count = int(fortran_constants.get(length.upper(), length)) if length else 1
                fields.append((e.group(1), kind, count))
        header = structs.get(name)
        prefix_ok = name == "epc_api" and header is not None and header[:len(fields)] == fields
        if header is None or (fields != header and not prefix_ok):
            failures.append(f"{path}: {name} differs from the header:\n  mirror {fields}\n  header {header}")
        mirrored += 1
    return len(fortran_constants), mirrored


class LawInfo(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_int64), ("law", ctypes.c_int32), ("closed_form", ctypes.c_int32),
                ("state_size", ctypes.c_int64), ("name", ctypes.c_char_p), ("source", ctypes.c_char_p)]


def check_catalogue(library_path, root, constants, structs, failures):
    names = [field for field, _, _ in structs["epc_law_info"]]
    if names != [field for field, _ in LawInfo._fields_]:
        failures.append(f"check_mirrors.py's LawInfo is not epc_law_info: {names}")
        return 0
    library = ctypes.CDLL(str(library_path))
    library.epc_law_info_get.argtypes = [ctypes.c_int32, ctypes.POINTER(LawInfo)]
    laws = {}
    for index in range(library.epc_law_count()):
        info = LawInfo(struct_size=ctypes.sizeof(LawInfo))
        if library.epc_law_info_get(index, ctypes.byref(info)) != 0:
            failures.append(f"epc_law_info_get({index}) failed")
            continue
        laws[info.name.decode()] = (info.law, info.state_size)
    header_laws = {name[len("EPC_LAW_"):].lower(): value for name, value in constants.items()
                   if name.startswith("EPC_LAW_")}
    if header_laws != {name: law for name, (law, _) in laws.items()}:
        failures.append(f"EPC_LAW_* of the header {header_laws} are not the catalogue's ids {laws}")
    readme = (root / "README.md").read_text()
    rows = dict(re.findall(r"^\| `(\w+)` \|.*\| (\d+) \|$", readme[readme.index("## The laws"):], flags=re.M)[:len(laws)])
    table = {name: int(state) for name, state in rows.items()}
    if table != {name: state for name, (_, state) in laws.items()}:
        failures.append(f"README law table {table} is not the catalogue {laws} (name and state size)")
    return len(laws)


def main():
    root = Path(sys.argv[1])
    header = (root / "capi/include/epcontact/epcontact.h").read_text()
    constants = header_constants(header)
    structs = header_structs(header, constants)
    failures = []
    for path in (root / "tests/python/c_reference.py", root / "bench/epc_ctypes.py"):
        n = check_ctypes(path, constants, structs, failures)
        print(f"{path.relative_to(root)}: {n} structs checked")
    n_constants, n_structs = check_fortran(root / "examples/user_subroutine/epcontact_dl.f90", constants, structs,
                                           failures)
    print(f"examples/user_subroutine/epcontact_dl.f90: {n_constants} constants, {n_structs} structs checked")
    if len(sys.argv) > 2:
        n = check_catalogue(Path(sys.argv[2]), root, constants, structs, failures)
        print(f"catalogue: {n} laws against the header's EPC_LAW_* and the README table")
    for failure in failures:
        print("MISMATCH", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
