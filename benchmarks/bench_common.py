"""What the benchmark scripts share: their common options, summary statistics of
repeated timings and an atomic JSON write (a crashed run never leaves half a results
file)."""
from __future__ import annotations

import argparse
import json
import pathlib
import statistics


def stats(values) -> dict:
    values = list(values)
    return {"median": statistics.median(values), "min": min(values), "max": max(values),
            "n": len(values)}


def write_json(path, data) -> pathlib.Path:
    out = pathlib.Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=1))
    tmp.replace(out)
    return out


def argument_parser(doc: str, json_default: str) -> argparse.ArgumentParser:
    """--repeats and --json, with the script's docstring as its help."""
    parser = argparse.ArgumentParser(description=doc,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", default=json_default)
    return parser
