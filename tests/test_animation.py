"""The animation in a real browser, the live viewer, and plan comparison."""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest

from cli.main import EXIT_BAD_INPUT, EXIT_OK, main
from tests.conftest import EXAMPLES

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
SKIN = np.array([0xE0, 0xB4, 0x8F])


@pytest.fixture(scope="module")
def planned(planned_example):
    """case-elbow's output folder as shipped: the run test_cli's plan-each-example test
    checks (tests/conftest.py), read here, never written."""
    run = planned_example("case-elbow")
    assert run.code == EXIT_OK
    return run.out


def test_animation_is_self_contained(planned):
    html = (planned / "animation.html").read_text()
    assert "<script src" not in html and "http://" not in html.split("<script>")[0]
    assert "MeshCat.Viewer" in html and "case-elbow" in html
    assert 0.5e6 < len(html) < 5e6


def _screenshot(page, budget_ms, path):
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--use-gl=swiftshader",
                        "--enable-unsafe-swiftshader", "--disable-gpu", "--no-first-run",
                        "--disable-background-networking", "--disable-component-update",
                        "--disable-sync", f"--user-data-dir={profile}", "--window-size=1000,700",
                        f"--virtual-time-budget={budget_ms}", f"--screenshot={path}",
                        f"file://{page}"], check=True, capture_output=True, timeout=120)
    from PIL import Image
    return np.asarray(Image.open(path).convert("RGB"), dtype=float)


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (Debian package "
                                              "'chromium'; .ci/run installs it)")
def test_animation_plays_in_chromium(planned, tmp_path):
    early = _screenshot(planned / "animation.html", 300, tmp_path / "early.png")
    late = _screenshot(planned / "animation.html", 1200, tmp_path / "late.png")
    for image in (early, late):
        assert image.std() > 20                                  # not a blank or grey page
        skin = np.all(np.abs(image - SKIN) < 40, axis=2).sum()
        assert skin > 2000, f"only {skin} body-coloured pixels: the lifter is not shown"
    changed = np.any(np.abs(early - late) > 30, axis=2).sum()
    assert changed > 1000, f"only {changed} pixels changed: the animation does not play"


def _server_pid(line: str) -> int:
    return int(re.search(r"server pid (\d+)", line).group(1))


def _gone(pid: int, wait_s: float = 5.0) -> bool:
    """The process has exited (a zombie awaiting its reaper counts as exited)."""
    for _ in range(int(wait_s / 0.1)):
        try:
            with open(f"/proc/{pid}/stat") as f:
                if f.read().rsplit(")", 1)[1].split()[0] in ("Z", "X"):
                    return True
        except FileNotFoundError:
            return True
        time.sleep(0.1)
    return False


def test_view_serves_and_stops(planned, capsys):
    assert main(["view", str(planned), "--seconds", "1"]) == EXIT_OK
    out = capsys.readouterr().out
    assert "http://127.0.0.1:" in out and "stopped the viewer" in out
    assert _gone(_server_pid(out))


def test_view_refuses_a_folder_without_a_plan(tmp_path, capsys):
    assert main(["view", str(tmp_path)]) == EXIT_BAD_INPUT
    assert "plan.json: no such file" in capsys.readouterr().err


def test_compare_prints_side_by_side_and_draws(planned, tmp_path, capsys):
    other = tmp_path / "protect-shoulder"
    # Without its cost curves: compare reads the plan, not them (~3x cheaper).
    assert main([str(EXAMPLES / "case-elbow.yaml"), "--weights", "5,5,1", "--no-figures",
                 "--no-curves", "--out", str(other)]) == EXIT_OK
    capsys.readouterr()
    out = tmp_path / "cmp"
    assert main(["compare", str(planned), str(other), "--out", str(out)]) == EXIT_OK
    table = capsys.readouterr().out
    assert "case-elbow" in table and "protect-shoulder" in table
    assert "1, 1, 5" in table and "5, 5, 1" in table and "effort_elbow_Nms" in table
    assert (out / "compare_paths.png").stat().st_size > 20_000
    assert (out / "compare_torques.png").stat().st_size > 20_000
    assert main(["compare", str(planned)]) == EXIT_BAD_INPUT


def test_viewer_server_dies_with_a_killed_plan_lift(planned):
    from tests.conftest import REPO
    process = subprocess.Popen([sys.executable, "-m", "cli", "view", str(planned)], cwd=REPO,
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = process.stdout.readline()
    assert "http://127.0.0.1:" in line
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    assert _gone(_server_pid(line)), "the Meshcat server outlived a killed plan-lift view"
