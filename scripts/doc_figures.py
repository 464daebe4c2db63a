#!/usr/bin/python3
"""Figures the docs give that do not depend on the machine (triangle counts,
areas, volumes, topology), checked against fresh runs of the command.

    scripts/doc_figures.py [--build build]            check (the test docs.figures runs this)
    scripts/doc_figures.py [--build build] --write    rewrite docs/checked_figures.tsv's values from fresh runs

Each row of docs/checked_figures.tsv names a doc file (a path under docs/, such
as commands/extract.md, or README.md for the front page), the arguments of an
`isomesh` run ({tmp} is a scratch folder; `--stats {tmp}/stats.json -q` is
added; `cache/data/` is $ISOMESH_DATA_DIR when that is set, as in
scripts/fetch_data.sh), a key of its --stats JSON, and the figure as that doc
writes it. The check fails where a run's figure differs from the row (at the
precision the doc writes it), where the doc does not exist, or where it does
not hold the row's text: after a change that moves a figure, run --write, then
edit the docs it names.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TABLE = REPO / "docs" / "checked_figures.tsv"
DATA = os.environ.get("ISOMESH_DATA_DIR", "")


def doc_path(doc):
    """The file a row's first column names: README.md at the top, else a path under docs/ (subfolders too)."""
    return REPO / doc if doc == "README.md" else REPO / "docs" / Path(doc)


def command_argv(command, tmp):
    """A row's isomesh arguments, with its scratch folder and data folder filled in."""
    argv = command.replace("{tmp}", tmp).split()
    if DATA:
        argv = [DATA.rstrip("/") + a[len("cache/data"):] if a == "cache/data" or a.startswith("cache/data/") else a
                for a in argv]
    return argv


def number_text(text):
    """The doc's text as a plain number string: digit groups joined, Unicode minus made ASCII."""
    return text.replace("\u2009", "").replace(" ", "").replace("\u2212", "-")


def same(value, text):
    """Whether a JSON value is the figure the doc writes, at the doc's precision."""
    if isinstance(value, bool):
        return text == ("yes" if value else "no")
    plain = number_text(text)
    if isinstance(value, int):
        return plain.lstrip("+") == str(value)
    digits = len(re.sub(r"[^0-9]", "", plain.split("e")[0]).lstrip("0")) or 1
    return f"{value:.{digits}g}" == f"{float(plain):.{digits}g}"


def written(value, old):
    """A fresh value written the way the doc wrote the old one (digit groups, minus sign, precision)."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        s = f"{value:,}".replace(",", " ") if " " in old else str(value)
        return s.replace("-", "\u2212") if "\u2212" in old else s
    digits = len(re.sub(r"[^0-9]", "", number_text(old).split("e")[0]).lstrip("0")) or 1
    return f"{value:.{digits}g}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, default=REPO / "build")
    parser.add_argument("--write", action="store_true")
    args = parser.parse_args()
    rows = [line.rstrip("\n").split("\t") for line in TABLE.read_text().splitlines() if line and not line.startswith("#")]
    runs = {}
    failures = []
    out_rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for doc, command, key, text in rows:
            if command not in runs:
                argv = [str(args.build / "bin" / "isomesh"), *command_argv(command, tmp),
                        "--stats", f"{tmp}/stats.json", "-q"]
                r = subprocess.run(argv, cwd=REPO, capture_output=True, text=True)
                if r.returncode != 0:
                    sys.exit(f"isomesh {command}: exit {r.returncode}: {r.stderr.strip()}")
                runs[command] = json.loads(Path(f"{tmp}/stats.json").read_text())
            value = runs[command][key]
            if not same(value, text):
                failures.append(f"{doc}: isomesh {command}: {key} is {value}, the doc says {text}")
            path = doc_path(doc)
            if not path.is_file():
                failures.append(f"{doc}: no such doc ({path.relative_to(REPO)}; isomesh {command}: {key})")
            elif text not in path.read_text():
                failures.append(f"{doc} does not hold '{text}' (isomesh {command}: {key})")
            out_rows.append((doc, command, key, written(value, text)))
    if args.write:
        header = [line for line in TABLE.read_text().splitlines() if line.startswith("#")]
        TABLE.write_text("\n".join(header + ["\t".join(r) for r in out_rows]) + "\n")
        print(f"{TABLE.relative_to(REPO)}: {len(out_rows)} figures written from fresh runs")
        return 0
    for f in failures:
        print(f)
    print(f"{len(rows) - len(failures)} of {len(rows)} figures agree" if not failures else f"{len(failures)} disagree")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
