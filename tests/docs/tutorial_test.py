#!/usr/bin/env python3
"""Runs docs/tutorial.md as a new user would: in an empty folder, every file block written, every command run.

usage: tutorial_test.py TUTORIAL.md TRACKDYN SOURCE_DIR WORK_DIR

The tutorial's blocks:
  ```console        lines starting with "$ " are commands (a trailing backslash continues one), the rest is output
  ```console setup  shown to the reader, not run: this script does the same (TD, PATH, an empty folder)
  ```LANG file=NAME the block's text is written to NAME before the commands that follow it
The commands run in one bash with `set -euo pipefail`, so each must exit 0. Afterwards every PNG that a command
names must exist and be a PNG. Exit status 0 when all of that holds, 1 otherwise.
"""
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

FENCE = re.compile(r"^```(\S*)(.*)$")


def steps(markdown):
    """The tutorial as a list of ("file", name, text) and ("command", text) in document order."""
    out = []
    lines = markdown.splitlines()
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m or not m.group(1):
            i += 1
            continue
        lang, info = m.group(1), m.group(2).split()
        body = []
        i += 1
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        i += 1
        name = next((w[len("file="):] for w in info if w.startswith("file=")), None)
        if name:
            out.append(("file", name, "\n".join(body) + "\n"))
        elif lang == "console" and "setup" not in info:
            command = None
            for line in body:
                if command is not None:  # a continuation line
                    command += "\n" + line
                elif line.startswith("$ "):
                    command = line[2:]
                else:
                    continue
                if not command.endswith("\\"):
                    out.append(("command", command))
                    command = None
            if command is not None:
                raise ValueError(f"unterminated command in the tutorial: {command!r}")
    return out


def main(argv):
    if len(argv) != 5:
        print(__doc__, file=sys.stderr)
        return 1
    tutorial, trackdyn, source, work = (pathlib.Path(a).resolve() for a in argv[1:])
    todo = steps(tutorial.read_text(encoding="utf-8"))
    commands = [s[1] for s in todo if s[0] == "command"]
    if not any(c.startswith("trackdyn run") for c in commands) or not any("sweep" in c for c in commands):
        print("tutorial_test: the tutorial has no run or no sweep command", file=sys.stderr)
        return 1
    # an empty folder, as in the tutorial's set-up block
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    script = ["set -euo pipefail"]
    for s in todo:
        if s[0] == "file":
            # the file's text as a quoted word: no heredoc terminator can clash with it
            script.append(f"printf '%s' {shlex.quote(s[2])} > {shlex.quote(s[1])}")
        else:
            script.append(f"echo '+ '{shlex.quote(s[1])} >&2")
            script.append(s[1])
    env = dict(os.environ)
    env["TD"] = str(source)
    env["PATH"] = f"{trackdyn.parent}{os.pathsep}{env.get('PATH', '')}"
    env["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
    env.pop("TRACKDYN_QUIET", None)
    run = subprocess.run(["bash", "-c", "\n".join(script)], cwd=work, env=env)
    if run.returncode != 0:
        print(f"tutorial_test: a command of the tutorial failed (exit {run.returncode})", file=sys.stderr)
        return 1
    pngs = sorted({w for c in commands for w in re.findall(r"[\w./-]+\.png", c)})
    # the notebook's figures: the PNG names the tutorial shows as the output of `ls figures`
    if "ls figures" in commands:
        pngs += [f"figures/{name}" for name in re.findall(r"^(\S+\.png)$", tutorial.read_text(encoding="utf-8"), re.M)]
    bad = [p for p in pngs if not (work / p).is_file() or (work / p).read_bytes()[:8] != b"\x89PNG\r\n\x1a\n"]
    if not pngs or bad:
        print(f"tutorial_test: missing or not PNG: {bad or 'no PNG named'}", file=sys.stderr)
        return 1
    print(f"tutorial_test: {len(commands)} commands passed in {work}; PNGs: {', '.join(pngs)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
