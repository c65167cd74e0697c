#!/usr/bin/env python3
"""Every relative link in README.md and docs/*.md points to a file or folder of the repository, every anchor
(#name) of a link to a Markdown file to one of its headings, and every image is a PNG under 150 kB (the README's
figures are committed; keep them small). Every citation `docs/model.md §N "Name"` in a tracked file names a
section §N of docs/model.md that has a sub-section "### Name".

usage: links_test.py SOURCE_DIR          exit 0 when all hold, 1 otherwise (each problem on stderr)
"""
import pathlib
import re
import subprocess
import sys

LINK = re.compile(r"(!?)\[[^\]]*\]\(([^)\s]+)\)")
MAX_IMAGE = 150 * 1024


def anchors(markdown):
    """GitHub's heading anchors: lower case, punctuation other than - and _ dropped, spaces to -."""
    out = set()
    for line in markdown.splitlines():
        m = re.match(r"^#{1,6}\s+(.*?)\s*$", line)
        if m:
            text = re.sub(r"[^\w\- ]", "", m.group(1).lower().replace("`", ""))
            out.add(text.replace(" ", "-"))
    return out


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 1
    root = pathlib.Path(argv[1]).resolve()
    docs = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    problems = []
    checked = 0
    for doc in docs:
        text = doc.read_text(encoding="utf-8")
        # links inside fenced code blocks are examples, not links
        text_no_code = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
        for image, target in LINK.findall(text_no_code):
            if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
                continue
            checked += 1
            path, _, anchor = target.partition("#")
            dest = (doc.parent / path).resolve() if path else doc
            where = f"{doc.relative_to(root)}: {target}"
            if not dest.exists():
                problems.append(f"{where}: no such file")
                continue
            if root not in dest.parents and dest != root:
                problems.append(f"{where}: outside the repository")
            if anchor and dest.suffix == ".md" and anchor not in anchors(dest.read_text(encoding="utf-8")):
                problems.append(f"{where}: no heading with the anchor #{anchor}")
            if image:
                data = dest.read_bytes()
                if data[:8] != b"\x89PNG\r\n\x1a\n":
                    problems.append(f"{where}: not a PNG")
                if len(data) > MAX_IMAGE:
                    problems.append(f"{where}: {len(data)} bytes, more than {MAX_IMAGE}")
    # citations of the model's sub-sections, e.g. docs/model.md §3 "Support stack"
    model = (root / "docs" / "model.md").read_text(encoding="utf-8")
    sections = {}
    current = None
    for line in model.splitlines():
        m = re.match(r"^## §(\d+)", line)
        if m:
            current = m.group(1)
            sections[current] = set()
        m = re.match(r"^### (.+?)\s*$", line)
        if m and current:
            sections[current].add(m.group(1))
    listed = subprocess.run(["git", "-C", str(root), "ls-files"], capture_output=True, text=True)
    files = listed.stdout.split() if listed.returncode == 0 else []
    cites = 0
    for name in files:
        path = root / name
        if name.startswith("fuzz/") or not path.is_file() or path.suffix in (".png", ".h5"):
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for sec, names in re.findall(r'docs/model\.md §(\d+)((?:,? "[^"]+")*)', text):
            cites += 1
            if sec not in sections:
                problems.append(f"{name}: docs/model.md §{sec}: no such section")
            for sub in re.findall(r'"([^"]+)"', names):
                if sub not in sections.get(sec, set()):
                    problems.append(f'{name}: docs/model.md §{sec} "{sub}": no such sub-section')
    print(f"links_test: {cites} citations of docs/model.md checked")
    for p in problems:
        print(f"links_test: {p}", file=sys.stderr)
    print(f"links_test: {checked} links in {len(docs)} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
