"""docs/cli.md documents every command and every option the program offers (issue 20): each command of
`trackdyn --help` has a "## COMMAND" section, and each option of `trackdyn COMMAND --help` appears in the page as
`--OPTION` (in backquotes). Fails naming what is missing.
usage: cli_doc_current.py TRACKDYN SOURCE_DIR"""
import pathlib
import re
import subprocess
import sys


def help_text(td, *args):
    p = subprocess.run([td, *args, "--help"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, f"{' '.join(args)} --help: exit {p.returncode}"
    return p.stdout


def main():
    td, src = sys.argv[1], pathlib.Path(sys.argv[2])
    doc = (src / "docs" / "cli.md").read_text()
    top = help_text(td)
    commands = re.findall(r"^  ([a-z]+) {2,}", top.split("Subcommands:", 1)[1], re.M)
    missing = []
    for cmd in commands:
        if not re.search(rf"^## {cmd}$", doc, re.M):
            missing.append(f"section '## {cmd}'")
        for opt in re.findall(r"^  (?:-\w,)?(--[a-z-]+)", help_text(td, cmd), re.M):
            if f"`{opt}" not in doc:
                missing.append(f"{cmd} {opt}")
    print(f"{len(commands)} commands checked")
    if missing:
        print("docs/cli.md lacks: " + ", ".join(missing))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
