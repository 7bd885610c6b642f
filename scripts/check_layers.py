#!/usr/bin/env python3
"""Checks that every #include of hsm's own headers points down the module layers.

The layer order is CMakeLists.txt's HSM_LAYERS (lowest first). Rules:
  lib/hsm/<m>/*     may include hsm/<n>/... only for n at or below m;
  tests/<m>/*       the same (tests/e2e and tests/common may include anything);
  apps/hsm/*        only hsm/core/... and hsm/pipeline/... (a command binds flags to its
                    pipeline's options and calls it);
and every included hsm header must exist.

Usage: check_layers.py [SOURCE_DIR]     exit 0 when clean, 1 with one line per violation
       check_layers.py --self-test       plants violations in a temporary tree and checks that
                                         each is reported (exit 0 when they all are)
"""
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tree_check  # noqa: E402

INCLUDE = re.compile(r'^\s*#\s*include\s+"hsm/([a-z_]+)/([^"]+)"')


def layers_of(root):
    text = open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8").read()
    m = re.search(r"set\(HSM_LAYERS\s+([^)]*)\)", text)
    if not m:
        raise SystemExit("check_layers: no set(HSM_LAYERS ...) in CMakeLists.txt")
    return m.group(1).split()


def sources(folder):
    for base, _, files in os.walk(folder):
        for f in sorted(files):
            if f.endswith((".h", ".cc", ".hpp", ".cpp")):
                yield os.path.join(base, f)


def check(root):
    layers = layers_of(root)
    rank = {m: i for i, m in enumerate(layers)}
    order = " -> ".join(layers)
    problems = []

    def scan(path, allowed, who):
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8", errors="replace") as f:
            for n, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                mod, header = m.group(1), m.group(2)
                inc = "hsm/%s/%s" % (mod, header)
                if not os.path.isfile(os.path.join(root, "lib", inc)):
                    problems.append("%s:%d: includes %s, which does not exist" % (rel, n, inc))
                elif mod not in rank:
                    problems.append("%s:%d: includes %s of '%s', not a module of HSM_LAYERS"
                                    % (rel, n, inc, mod))
                elif not allowed(mod):
                    problems.append("%s:%d: includes %s: %s may not use '%s' (layers, lowest "
                                    "first: %s)" % (rel, n, inc, who, mod, order))

    # Module folders: lib/hsm/<m>/ and tests/<m>/ (but tests/e2e and tests/common).
    for base, exempt, missing, who in (
            ("lib/hsm", (), "a module folder missing from HSM_LAYERS", "module '%s'"),
            ("tests", ("e2e", "common"), "a test folder that is no module of HSM_LAYERS",
             "a test of '%s'")):
        top = os.path.join(root, base)
        for mod in sorted(os.listdir(top)) if os.path.isdir(top) else []:
            if mod in exempt or not os.path.isdir(os.path.join(top, mod)):
                continue
            if mod not in rank:
                problems.append("%s/%s: %s" % (base, mod, missing))
                continue
            for path in sources(os.path.join(top, mod)):
                scan(path, lambda n, m=mod: rank[n] <= rank[m], who % mod)
    apps = os.path.join(root, "apps")
    for path in sources(apps) if os.path.isdir(apps) else []:
        scan(path, lambda n: n in ("core", "pipeline"),
             "the command line (core and pipeline only)")
    return problems


def self_test():
    cases = {
        "lib/hsm/perception/x.h": '#include "hsm/learn/y.h"\n',  # upward
        "tests/io/x_test.cc": '#include "hsm/sim/z.h"\n',  # a test reaching up
        "apps/hsm/cmd_x.cc": '#include "hsm/mapping/w.h"\n',  # a command past its pipeline
        "lib/hsm/core/a.h": '#include "hsm/core/missing.h"\n',  # no such header
        "lib/hsm/stray/b.h": "",  # a module not in the order
    }
    expected = ["perception/x.h:1", "io/x_test.cc:1", "cmd_x.cc:1", "core/a.h:1",
                "lib/hsm/stray"]
    with tempfile.TemporaryDirectory() as root:
        with open(os.path.join(root, "CMakeLists.txt"), "w") as f:
            f.write("set(HSM_LAYERS core io perception learn mapping sim pipeline)\n")
        for rel in ["lib/hsm/learn/y.h", "lib/hsm/sim/z.h", "lib/hsm/mapping/w.h",
                    "lib/hsm/core/ok.h", "lib/hsm/io/fine.h"]:
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            open(os.path.join(root, rel), "w").close()
        for rel, text in cases.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        # Allowed: downward and same-module includes, e2e anything.
        with open(os.path.join(root, "lib/hsm/io/fine.h"), "w") as f:
            f.write('#include "hsm/core/ok.h"\n#include "hsm/io/fine.h"\n')
        os.makedirs(os.path.join(root, "tests/e2e"))
        with open(os.path.join(root, "tests/e2e/e.cc"), "w") as f:
            f.write('#include "hsm/sim/z.h"\n')
        found = check(root)
    return tree_check.self_test_verdict("check_layers", found, expected)


def main():
    return tree_check.main(
        "check_layers", check, self_test,
        lambda n: "%d include(s) break the module layers" % n,
        lambda root: "every include of lib/, tests/ and apps/ follows the layers")


if __name__ == "__main__":
    sys.exit(main())
