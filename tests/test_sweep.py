"""plan-lift population and sweep: CSV in, resumable results out, local and on Dask."""
import csv
import os
import signal
import subprocess
import sys
import time

import pytest

from cli.main import EXIT_BAD_INPUT, EXIT_OK, main
from tests.conftest import REPO


def _rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def _population(tmp_path, n, seed=5, name="pop.csv"):
    path = tmp_path / name
    assert main(["population", "--n", str(n), "--seed", str(seed), "--out", str(path)]) == EXIT_OK
    return path


def test_population_csv_is_reproducible(tmp_path, capsys):
    assert main(["population", "--n", "4", "--seed", "2"]) == EXIT_OK
    first = capsys.readouterr().out
    assert main(["population", "--n", "4", "--seed", "2"]) == EXIT_OK
    assert capsys.readouterr().out == first
    lines = first.strip().splitlines()
    assert lines[0] == "name,body_mass_kg,upper_arm_m,forearm_m,biacromial_m,shoulder,elbow"
    assert len(lines) == 5
    path = _population(tmp_path, 3)
    assert main(["population", "--n", "3", "--out", str(path)]) == EXIT_BAD_INPUT
    assert "exists; use --force" in capsys.readouterr().err


@pytest.mark.parametrize("content, message", [
    ("body_mass_kg,upper_arm_m\n70,0.3\n", "header row with a 'name' column"),
    ("name,body_mass_kg,upper_arm_m,forearm_m,biacromial_m\na,70,31,0.25,0.4\n",
     "line 2: field 'upper_arm_m' = 31 m"),
    ("name,body_mass_kg,upper_arm_m,forearm_m,biacromial_m\na,70,0.3,0.25,0.4\n"
     "a,71,0.3,0.25,0.4\n", "line 3: name 'a' appears twice"),
    ("name,body_mass_kg,upper_arm_m,forearm_m,biacromial_m\n", "no subjects"),
    ("name,body_mass_kg,upper_arm_m,forearm_m,biacromial_m\na,heavy,0.3,0.25,0.4\n",
     "'body_mass_kg' must be a number"),
    ("name,body_mass_kg,upper_arm_m,forearm_m,biacromial_m,knee\na,70,0.3,0.25,0.4,ok\n",
     "unknown field 'knee'"),
    ("name,body_mass_kg,upper_arm_m,forearm_m,biacromial_m\na,70,0.3,0.25,0.4,extra\n",
     "more cells than header columns"),
])
def test_bad_population_files(content, message, tmp_path, capsys):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    assert main(["sweep", str(path), "--out", str(tmp_path / "out")]) == EXIT_BAD_INPUT
    assert message in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_sweep_runs_and_resumes_without_duplicates(tmp_path, capsys):
    population = _population(tmp_path, 6)
    out = tmp_path / "sweep"
    assert main(["sweep", str(population), "--out", str(out), "--workers", "2"]) == EXIT_OK
    rows = _rows(out / "results.csv")
    assert sorted(r["name"] for r in rows) == [f"subject-5-{i:05d}" for i in range(6)]
    assert all(r["status"] == "solved" for r in rows)
    assert {"grip_width_pct", "effort_elbow_Nms", "path_shape", "solve_s"} <= set(rows[0])
    assert float(rows[0]["grip_width_pct"]) > 100
    capsys.readouterr()
    assert main(["sweep", str(population), "--out", str(out), "--workers", "2"]) == EXIT_OK
    assert "6 already in" in capsys.readouterr().err
    assert _rows(out / "results.csv") == rows
    # Other settings in the same folder would mix incomparable rows.
    assert main(["sweep", str(population), "--out", str(out), "--model", "A"]) == EXIT_BAD_INPUT
    assert "other settings" in capsys.readouterr().err


@pytest.mark.slow
def test_killed_sweep_resumes_cleanly(tmp_path):
    population = _population(tmp_path, 12, seed=9)
    out = tmp_path / "sweep"
    command = [sys.executable, "-m", "cli", "sweep", str(population), "--out", str(out),
               "--workers", "2"]
    process = subprocess.Popen(command, cwd=REPO, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, start_new_session=True)
    results = out / "results.csv"
    deadline = time.time() + 120
    while time.time() < deadline and (not results.exists() or len(_rows(results)) < 3):
        time.sleep(0.2)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    finished = _rows(results)
    assert 3 <= len(finished) < 12
    with open(results, "a") as f:          # a torn last line, as a kill mid-write leaves
        f.write("subject-9-00011,solv")
    subprocess.run(command, cwd=REPO, check=True, capture_output=True)
    rows = _rows(results)
    names = [r["name"] for r in rows]
    assert sorted(names) == [f"subject-9-{i:05d}" for i in range(12)]      # none lost, none twice
    assert rows[:len(finished)] == finished
    assert all(r["status"] == "solved" for r in rows)


@pytest.mark.slow
def test_sweep_on_a_dask_local_cluster(tmp_path):
    pytest.importorskip("distributed")
    population = _population(tmp_path, 4, seed=11)
    out = tmp_path / "dask"
    assert main(["sweep", str(population), "--out", str(out), "--executor", "dask",
                 "--workers", "2"]) == EXIT_OK
    rows = _rows(out / "results.csv")
    assert sorted(r["name"] for r in rows) == [f"subject-11-{i:05d}" for i in range(4)]
    assert all(r["status"] == "solved" for r in rows)
