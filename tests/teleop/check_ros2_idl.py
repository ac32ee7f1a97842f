#!/usr/bin/env python3
"""Checks the project's ROS 2 IDL (every struct in a `<package>::msg::dds_` module of the given
files) against the upstream message definitions: ROS 2 Humble's .msg files as npm's
@foxglove/rosmsg-msgs-common ships them (msgdefs/ros2humble/<package>/msg/<Type>.msg). Field
by field: the same names in the same order, and each type the IDL spelling of the .msg type
(float64 -> double, int32 -> long, uint32 -> unsigned long, string -> string, T[] ->
sequence<T>, T[N] -> T name[N], pkg/Type or Type -> pkg::msg::dds_::Type_), as rosidl
generates it for DDS. Exit 0 when every struct matches and at least one was checked.

  check_ros2_idl.py MSGDEFS_DIR IDL_FILE...
"""
import os
import re
import sys

PRIMITIVES = {"float64": "double", "float32": "float", "int32": "long", "uint32": "unsigned long",
              "int64": "long long", "uint64": "unsigned long long", "int16": "short",
              "uint16": "unsigned short", "int8": "octet", "uint8": "octet", "byte": "octet",
              "bool": "boolean", "string": "string", "char": "char"}


def idl_structs(path):
    """{(package, Type_): [(field type, field name, array length or None)]} of one IDL file."""
    text = re.sub(r"//[^\n]*", "", open(path).read())
    out = {}
    stack = []
    tokens = re.finditer(r"module\s+(\w+)\s*\{|struct\s+(\w+)\s*\{([^}]*)\}\s*;|\}\s*;", text)
    for t in tokens:
        if t.group(1):
            stack.append(t.group(1))
        elif t.group(2):
            fields = []
            for line in t.group(3).split(";"):
                line = " ".join(line.split())
                if not line:
                    continue
                m = re.fullmatch(r"(.+?)\s+(\w+)(?:\[(\d+)\])?", line)
                if not m:
                    raise SystemExit("%s: cannot read the field '%s' of %s" % (path, line, t.group(2)))
                fields.append((m.group(1).replace(" ", ""), m.group(2), m.group(3)))
            if len(stack) == 3 and stack[1:] == ["msg", "dds_"]:
                out[(stack[0], t.group(2))] = fields
        else:
            stack.pop()
    return out


def msg_fields(msgdefs, package, name):
    path = os.path.join(msgdefs, package, "msg", name + ".msg")
    if not os.path.exists(path):
        raise SystemExit("no upstream definition %s" % path)
    fields = []
    for line in open(path):
        if line.startswith("===="):
            break  # what follows are the definitions it depends on
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        if "=" in line:
            continue  # a constant ("int8 FOO=1"); "float64 x 0" is a field with its default
        parts = line.split()
        fields.append((parts[0], parts[1], path))
    return fields


def expected(msg_type, package):
    """The IDL (type, array length) rosidl gives a .msg field type."""
    m = re.fullmatch(r"([\w/]+)(\[(\d*)\])?", msg_type)
    base, array, length = m.group(1), m.group(2), m.group(3)
    if base in PRIMITIVES:
        idl = PRIMITIVES[base].replace(" ", "")
    else:
        pkg, _, t = base.rpartition("/")
        idl = "%s::msg::dds_::%s_" % (pkg or package, t)
    if array and not length:
        return "sequence<%s>" % idl, None
    return idl, length


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    msgdefs = sys.argv[1]
    failures, checked = 0, 0
    known = {}
    for f in sys.argv[2:]:
        known.update(idl_structs(f))
    for (package, type_), fields in sorted(known.items()):
        upstream = msg_fields(msgdefs, package, type_.rstrip("_"))
        checked += 1
        before = failures
        if len(upstream) != len(fields):
            print("%s/%s: %d fields, upstream %d" % (package, type_, len(fields), len(upstream)))
            failures += 1
            continue
        for (idl_type, idl_name, idl_len), (msg_type, msg_name, path) in zip(fields, upstream):
            want_type, want_len = expected(msg_type, package)
            # A type of the same module may be named without its module path.
            same = idl_type == want_type or "%s::msg::dds_::%s" % (package, idl_type) == want_type
            if idl_name != msg_name or not same or idl_len != want_len:
                print("%s/%s: field %s %s%s, upstream %s %s (%s)" % (
                    package, type_, idl_type, idl_name, "[%s]" % idl_len if idl_len else "",
                    msg_type, msg_name, path))
                failures += 1
        if failures == before:
            print("%s/msg/%s: %d fields as upstream" % (package, type_.rstrip("_"), len(fields)))
    if checked == 0:
        print("no ROS 2 struct found in", sys.argv[2:])
        return 1
    print("%d ROS 2 types checked, %d mismatches" % (checked, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
