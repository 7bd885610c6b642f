#!/usr/bin/env python3
"""Checks the user documentation against the tree, so that it does not drift from the code.

For README.md and every docs/**/*.md:
  - every relative Markdown link resolves to a file of the repository, and its #anchor (if any)
    to a heading of that file (GitHub's anchor rule);
  - every code path it names in backticks exists: `lib/...`, `apps/...`, `tests/...`,
    `bench/...`, `scripts/...`, `configs/...`, `datasets/...`, `cmake/...`, and a module's
    header as `<module>/<file>.h` (under lib/hsm/);
  - it speaks of the product: no "issue N" and no session diary;
and README.md stays a front door of at most 150 lines.

Usage: check_docs.py [SOURCE_DIR]   exit 0 when clean, 1 with one line per problem
       check_docs.py --self-test     plants problems in a temporary tree, checks each is reported
"""
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tree_check  # noqa: E402

MODULES = "core|geometry|grid|io|perception|learn|mapping|planning|sim|viz|eval|pipeline"
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
CODE = re.compile(r"`([^`\n]+)`")
TREE_PATH = re.compile(r"^(lib|apps|tests|bench|scripts|configs|datasets|cmake)/[\w./-]*[\w]$")
MODULE_HEADER = re.compile(r"^(%s)/[\w/]+\.h$" % MODULES)
DIARY = re.compile(r"\b(issue \d+|this session|last session|next session)\b", re.I)
MAX_README_LINES = 150


def anchor(heading):
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors_of(path):
    out = set()
    in_code = False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            in_code = not in_code
        elif not in_code and line.startswith("#"):
            out.add(anchor(line.lstrip("#")))
    return out


def docs_of(root):
    files = [os.path.join(root, "README.md")]
    for base, _, names in os.walk(os.path.join(root, "docs")):
        files += [os.path.join(base, n) for n in sorted(names) if n.endswith(".md")]
    return [f for f in files if os.path.isfile(f)]


def check(root):
    problems = []
    for path in docs_of(root):
        rel = os.path.relpath(path, root)
        lines = open(path, encoding="utf-8").read().splitlines()
        if rel == "README.md" and len(lines) > MAX_README_LINES:
            problems.append("README.md: %d lines (at most %d: the rest belongs in docs/)" %
                            (len(lines), MAX_README_LINES))
        in_code = False
        for n, line in enumerate(lines, 1):
            if line.startswith("```"):
                in_code = not in_code
                continue
            if DIARY.search(line):
                problems.append("%s:%d: speaks of the work, not the product: '%s'" %
                                (rel, n, DIARY.search(line).group(0)))
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+:", target):  # http:, mailto:
                    continue
                file_part, _, frag = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) \
                    if file_part else path
                if not os.path.exists(dest):
                    problems.append("%s:%d: link to %s, which does not exist" % (rel, n, target))
                elif frag and dest.endswith(".md") and frag not in anchors_of(dest):
                    problems.append("%s:%d: link to %s: no heading '#%s' there" %
                                    (rel, n, target, frag))
            if in_code:
                continue
            for code in CODE.findall(line):
                code = code.strip()
                if TREE_PATH.match(code) and not os.path.exists(os.path.join(root, code)):
                    problems.append("%s:%d: names %s, which does not exist" % (rel, n, code))
                elif MODULE_HEADER.match(code) and \
                        not os.path.exists(os.path.join(root, "lib", "hsm", code)):
                    problems.append("%s:%d: names %s, not a header of lib/hsm" % (rel, n, code))
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "docs"))
        os.makedirs(os.path.join(root, "lib/hsm/core"))
        open(os.path.join(root, "lib/hsm/core/error.h"), "w").close()
        with open(os.path.join(root, "docs/a.md"), "w") as f:
            f.write("# Title\n\n## Real section\n\n"
                    "[ok](b.md) [ok](#real-section) `core/error.h` `lib/hsm/core/error.h`\n"
                    "[broken](missing.md) [bad anchor](#nowhere) `core/gone.h` `bench/none.sh`\n"
                    "As issue 12 asked.\n")
        with open(os.path.join(root, "docs/b.md"), "w") as f:
            f.write("# B\n")
        with open(os.path.join(root, "README.md"), "w") as f:
            f.write("[docs](docs/a.md#real-section)\n" * (MAX_README_LINES + 1))
        found = check(root)
    expected = ["missing.md", "#nowhere", "core/gone.h", "bench/none.sh", "issue 12",
                "README.md: %d lines" % (MAX_README_LINES + 1)]
    return tree_check.self_test_verdict("check_docs", found, expected)


def main():
    return tree_check.main(
        "check_docs", check, self_test,
        lambda n: "%d problem(s) in README.md and docs/" % n,
        lambda root: "%d files, every link and code path resolves" % len(docs_of(root)))


if __name__ == "__main__":
    sys.exit(main())
