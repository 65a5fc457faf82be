#!/usr/bin/env python3
"""Checks README.md and docs/*.md, without the build:

- every relative link and image resolves to a file or folder of the repository, and a `#anchor`
  to a heading of the linked file (GitHub's heading ids);
- README.md stays within 15,000 characters;
- every docs/*.md page is linked from README.md;
- the Quick start holds exactly the two commands `bash examples/scripts/demo.sh` and
  `bash tests/scripts/test.sh`, and .ci/run calls the test command verbatim (the demo itself is run
  by the readme_quickstart test, tests/cli/readme_test.sh).

First it checks itself on a small made-up tree (each kind of defect must be reported), then the
repository. Usage: tests/cli/docs_test.py [REPO_ROOT]   (default: this file's repository).
Exit 0 when everything holds, else 1 with one line per problem. Python 3 standard library only.
"""
import os
import re
import sys
import tempfile

README_LIMIT = 15000
QUICK_START = ["bash examples/scripts/demo.sh", "bash tests/scripts/test.sh"]
LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")
FENCE = re.compile(r"^\s*(```|~~~)")


def prose_lines(text):
    """(line number, line) of the text outside fenced code blocks."""
    fenced = False
    for n, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield n, line


def slug(heading):
    """GitHub's id of a heading: lower case, punctuation dropped, spaces to hyphens."""
    h = re.sub(r"`([^`]*)`", r"\1", heading.strip()).lower()
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def anchors(path):
    ids, seen = set(), {}
    with open(path, encoding="utf-8") as f:
        text = f.read()
    for _, line in prose_lines(text):
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        s = slug(m.group(1))
        k = seen.get(s, 0)
        seen[s] = k + 1
        ids.add(s if k == 0 else "%s-%d" % (s, k))
    return ids


def links(text):
    """(line number, target) of every Markdown link and image outside code."""
    for n, line in prose_lines(text):
        line = re.sub(r"`[^`]*`", "code", line)
        for m in LINK.finditer(line):
            yield n, m.group(1)


def check_links(root, page, problems):
    with open(page, encoding="utf-8") as f:
        text = f.read()
    rel = os.path.relpath(page, root)
    for n, target in links(text):
        if SCHEME.match(target):
            continue  # http:, https:, mailto: — not checked here
        path, _, anchor = target.partition("#")
        dest = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
        if not os.path.realpath(dest).startswith(os.path.realpath(root) + os.sep):
            problems.append("%s:%d: link '%s' leaves the repository" % (rel, n, target))
            continue
        if not os.path.exists(dest):
            problems.append("%s:%d: link '%s': %s does not exist"
                            % (rel, n, target, os.path.relpath(dest, root)))
            continue
        if anchor and dest.endswith(".md") and anchor not in anchors(dest):
            problems.append("%s:%d: link '%s': no heading with id '%s' in %s"
                            % (rel, n, target, anchor, os.path.relpath(dest, root)))


def quick_start(text):
    """The lines of the first ```sh block after '## Quick start', or None."""
    lines = text.splitlines()
    start = next((i for i, l in enumerate(lines) if l.startswith("## Quick start")), None)
    if start is None:
        return None
    block, inside = [], False
    for l in lines[start + 1:]:
        if not inside and l.startswith("```sh"):
            inside = True
        elif inside and l.startswith("```"):
            return block
        elif inside:
            block.append(l)
        elif l.startswith("## "):
            return None
    return None


def check(root):
    problems = []
    readme = os.path.join(root, "README.md")
    docs = os.path.join(root, "docs")
    if not os.path.isfile(readme):
        return ["README.md is missing"]
    pages = [readme] + sorted(os.path.join(docs, p) for p in os.listdir(docs)
                              if p.endswith(".md")) if os.path.isdir(docs) else [readme]
    for page in pages:
        check_links(root, page, problems)
    with open(readme, encoding="utf-8") as f:
        text = f.read()
    if len(text) > README_LIMIT:
        problems.append("README.md: %d characters, more than %d" % (len(text), README_LIMIT))
    linked = {os.path.normpath(os.path.join(root, t.partition("#")[0])) for _, t in links(text)}
    for page in pages[1:]:
        if page not in linked:
            problems.append("README.md: does not link %s" % os.path.relpath(page, root))
    block = quick_start(text)
    if block is None:
        problems.append("README.md: no ```sh block under '## Quick start'")
    else:
        commands = [re.sub(r"\s*#.*", "", l).strip() for l in block if l.strip()]
        if commands != QUICK_START:
            problems.append("README.md: the Quick start must hold exactly the commands %s, has %s"
                            % (QUICK_START, commands))
    ci = os.path.join(root, ".ci", "run")
    if not os.path.isfile(ci):
        problems.append(".ci/run is missing")
    else:
        with open(ci, encoding="utf-8") as f:
            if QUICK_START[1] not in (l.rstrip("\n") for l in f):
                problems.append(".ci/run does not call '%s' verbatim" % QUICK_START[1])
    return problems


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


GOOD_README = """# T

![pic](img/a.png)

## Quick start (Debian 12)

```sh
bash examples/scripts/demo.sh    # main job
bash tests/scripts/test.sh    # tests
```

See [the guide](docs/guide.md#the-ssvjson-format-v1) and [x](https://example.org/none).
`[not a link](nowhere.md)`

```
[also not a link](nowhere.md)
```
"""
GOOD_GUIDE = """# Guide

## The `.ssv.json` format (v1)

[back](../README.md#quick-start-debian-12), [self](#guide), [folder](../img)
"""


def self_test():
    """Each defect must be reported on a made-up tree, and the clean tree must pass."""
    cases = {
        "clean": ({}, None),
        "missing image": ({"README.md": GOOD_README.replace("img/a.png", "img/b.png")},
                          "img/b.png does not exist"),
        "missing page": ({"docs/guide.md": GOOD_GUIDE.replace("../README.md", "../READ.md")},
                         "READ.md does not exist"),
        "bad anchor": ({"docs/guide.md": GOOD_GUIDE.replace("#guide", "#guide-2")},
                       "no heading with id 'guide-2'"),
        "too long": ({"README.md": GOOD_README + "x" * README_LIMIT}, "characters, more than"),
        "page not linked": ({"docs/other.md": "# Other\n"}, "does not link docs/other.md"),
        "third command": ({"README.md": GOOD_README.replace(
            "bash tests/scripts/test.sh    # tests", "bash tests/scripts/test.sh\nmake")},
            "must hold exactly the commands"),
        "changed command": ({"README.md": GOOD_README.replace(
            "scripts/demo.sh", "scripts/demo2.sh")}, "must hold exactly the commands"),
        ".ci/run": ({".ci/run": "bash tests/scripts/test.sh --quick\n"}, "does not call"),
    }
    failures = []
    for name, (changes, expected) in cases.items():
        with tempfile.TemporaryDirectory() as root:
            files = {"README.md": GOOD_README, "docs/guide.md": GOOD_GUIDE, "img/a.png": "png",
                     ".ci/run": "#!/bin/sh\nbash tests/scripts/test.sh\n"}
            files.update(changes)
            for rel, text in files.items():
                write(root, rel, text)
            problems = check(root)
            if expected is None and problems:
                failures.append("self-test %s: unexpected %s" % (name, problems))
            elif expected is not None and not any(expected in p for p in problems):
                failures.append("self-test %s: '%s' not reported (got %s)"
                                % (name, expected, problems))
            elif expected is not None and len(problems) != 1:
                failures.append("self-test %s: expected one problem, got %s" % (name, problems))
    return failures


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    failures = self_test()
    if failures:
        print("\n".join(failures))
        return 1
    problems = check(root)
    if problems:
        print("\n".join(problems))
        return 1
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        size = len(f.read())
    print("docs ok: links and images of README.md and docs/ resolve; README.md %d characters"
          % size)
    return 0


if __name__ == "__main__":
    sys.exit(main())
