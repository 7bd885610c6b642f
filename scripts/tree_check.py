"""What check_layers.py and check_docs.py share: the self-test verdict and the command line."""
import os
import sys


def self_test_verdict(name, found, expected):
    """0 when every expected fragment is in some problem found and every problem is expected."""
    missing = [e for e in expected if not any(e in p for p in found)]
    extra = [p for p in found if not any(e in p for e in expected)]
    for p in found:
        print("self-test found: " + p)
    if missing or extra:
        print("%s self-test FAILED: missing %s, unexpected %s" % (name, missing, extra))
        return 1
    print("%s self-test: all %d planted problems reported" % (name, len(expected)))
    return 0


def main(name, check, self_test, failed, passed):
    """`name [SOURCE_DIR]` or `name --self-test`; check(root) lists the problems, failed(n) and
    passed(root) word the last line."""
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), ".."))
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print("%s: %s" % (name, failed(len(problems))))
        return 1
    print("%s: %s" % (name, passed(root)))
    return 0
