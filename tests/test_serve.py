"""plan-lift serve (issue 16, and the web paragraph of issue 17): the form, its checks, the
plan page in a real headless Chromium, limits, tokens, concurrent lifters."""
import http.client
import json
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.parse
import urllib.request

import numpy as np
import pytest
import yaml

from cli.files import UserError, read_subject
from cli.serve import access_token, banner, is_loopback
from cli.web_form import subject_mapping
from tests.conftest import EXAMPLES, REPO

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
START_TIMEOUT_S = 30
PLAN_TIMEOUT_S = 240        # a case-elbow plan with its grip curve: ~10 s alone on a core


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    def __init__(self, data_dir, *extra):
        self.port = _free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.process = subprocess.Popen(
            [sys.executable, "-m", "cli", "serve", "--port", str(self.port), "--data-dir",
             str(data_dir), "--workers", "2", *extra], cwd=REPO, stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, text=True)
        self.banner = self._wait_for_banner()

    def _wait_for_banner(self) -> str:
        line = self.process.stdout.readline()      # printed before uvicorn starts
        deadline = time.monotonic() + START_TIMEOUT_S
        while time.monotonic() < deadline:
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=1):
                    return line
            except OSError:
                if self.process.poll() is not None:
                    raise RuntimeError(f"serve exited: {self.process.stderr.read()}")
                time.sleep(0.2)
        raise RuntimeError("serve did not start")

    def stop(self):
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    s = Server(tmp_path_factory.mktemp("web") / "data")
    yield s
    s.stop()


def _post(url, fields: dict):
    data = urllib.parse.urlencode(fields).encode()
    request = urllib.request.Request(url + "/plan", data=data, method="POST")
    opener = urllib.request.build_opener(_NoRedirect)
    try:
        with opener.open(request, timeout=30) as response:
            return response.status, response.headers, response.read().decode()
    except urllib.error.HTTPError as error:
        return error.code, error.headers, error.read().decode()


class _NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args, **kwargs):
        return None


def _get(url):
    try:
        with urllib.request.urlopen(url, timeout=30) as response:
            return response.status, response.read().decode(errors="replace")
    except urllib.error.HTTPError as error:
        return error.code, error.read().decode(errors="replace")


def _form_values(subject: dict) -> dict:
    return {**{k: str(v) for k, v in subject.items()}, "model": "B", "exercise": "flat-bench"}


def _wait_done(server, job_path: str) -> str:
    deadline = time.monotonic() + PLAN_TIMEOUT_S
    while time.monotonic() < deadline:
        status, page = _get(server.url + job_path)
        if 'id="state">Plan ready' in page or "No plan:" in page:
            return page
        time.sleep(1)
    raise AssertionError(f"{job_path}: no plan after {PLAN_TIMEOUT_S} s")


# --- the form's checks are the subject file's ------------------------------------------

def test_form_messages_are_the_yaml_readers(tmp_path):
    bad = {"name": "Anna", "body_mass_kg": "62.7", "upper_arm_m": "31", "forearm_m": "0.22",
           "biacromial_m": "0.35"}
    _, errors = subject_mapping(bad)
    path = tmp_path / "anna.yaml"
    path.write_text(yaml.safe_dump({**bad, "body_mass_kg": 62.7, "upper_arm_m": 31,
                                    "forearm_m": 0.22, "biacromial_m": 0.35}))
    with pytest.raises(UserError) as error:
        read_subject(path)
    assert list(errors) == ["upper_arm_m"]
    assert errors["upper_arm_m"].split(": ", 1)[1] == str(error.value).split(": ", 1)[1]
    assert "did you mean 0.31?" in errors["upper_arm_m"]


def test_form_reports_every_bad_field_and_reads_no_yaml():
    _, errors = subject_mapping({"name": "010", "body_mass_kg": "1:10", "upper_arm_m": "",
                                 "forearm_m": "0.22", "biacromial_m": "0.35", "sex": "x"})
    assert set(errors) == {"body_mass_kg", "upper_arm_m", "sex"}
    assert "got '1:10'" in errors["body_mass_kg"]
    mapping, errors = subject_mapping({"name": "010", "body_mass_kg": "62.7",
                                       "upper_arm_m": "0.27", "forearm_m": "0.22",
                                       "biacromial_m": "0.35"})
    assert errors == {} and mapping["name"] == "010"


def test_bad_form_is_shown_beside_its_fields(server):
    status, _, page = _post(server.url, {"name": "", "body_mass_kg": "62.7",
                                         "upper_arm_m": "31", "forearm_m": "0.22",
                                         "biacromial_m": "0.35", "model": "B",
                                         "exercise": "../../etc/passwd"})
    assert status == 422
    assert 'id="error-name">form: missing required field(s): name' in page
    assert re.search(r'id="error-upper_arm_m">form: field &#39;upper_arm_m&#39; = 31 m is '
                     r'outside the plausible range', page)
    assert 'id="error-exercise">' in page
    assert 'value="31"' in page                 # what the user typed is kept


def test_limits_and_paths(server):
    status, _, _ = _post(server.url, {"name": "x" * 20000})
    assert status == 413
    # A chunked body has no length to check up front: it is counted as it arrives.
    connection = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
    connection.request("POST", "/plan", body=iter([b"name=" + b"y" * 9000] * 3),
                       headers={"Content-Type": "application/x-www-form-urlencoded"},
                       encode_chunked=True)
    assert connection.getresponse().status == 413
    connection.close()
    for path in ("/plans/../../etc/passwd", "/plans/0123", "/plans/%2e%2e%2fjob.json",
                 "/plans/" + "0" * 32, "/plans/" + "0" * 32 + "/files/plan.json"):
        assert _get(server.url + path)[0] == 404, path


def test_access_token_rules():
    assert is_loopback("127.0.0.1") and is_loopback("::1") and not is_loopback("0.0.0.0")
    assert access_token("127.0.0.1", None) is None
    assert len(access_token("0.0.0.0", None)) >= 12          # generated for a network
    with pytest.raises(UserError):
        access_token("127.0.0.1", "short")


def test_a_network_address_warns_and_prints_its_token():
    token = access_token("0.0.0.0", None)
    warning, line = banner("0.0.0.0", 8000, token, "plans", 2)
    assert "WARNING" in warning and "0.0.0.0" in warning
    assert f"http://localhost:8000/?token={token}" in line
    assert banner("127.0.0.1", 8000, None, "plans", 2) == (
        None, "plan-lift serve: open http://127.0.0.1:8000/ in a browser (plans kept in "
              "plans; 2 solved at once); Ctrl-C stops it")


def test_a_killed_server_leaves_no_solver_running(tmp_path):
    from tests.test_animation import _gone
    s = Server(tmp_path / "data")
    try:
        status, headers, _ = _post(s.url, _form_values(
            yaml.safe_load((EXAMPLES / "case-shoulder.yaml").read_text())))
        assert status == 303
        state = tmp_path / "data" / headers["Location"].rsplit("/", 1)[1] / "job.json"
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and "pid" not in json.loads(state.read_text()):
            time.sleep(0.1)
        pid = json.loads(state.read_text())["pid"]
        assert not _gone(pid, wait_s=0.2), "the job ended before the server was killed"
        s.process.kill()
        s.process.wait()
        assert _gone(pid), "a plan job outlived its killed server"
    finally:
        s.stop()
    # A new server on the same folder marks the job that never finished.
    s = Server(tmp_path / "data")
    try:
        assert json.loads(state.read_text())["state"] == "failed"
        assert "the server stopped before this plan finished" in _get(
            s.url + headers["Location"])[1]
    finally:
        s.stop()


def test_a_token_guards_every_page(tmp_path):
    token = "a-long-enough-token"
    s = Server(tmp_path / "data", "--token", token)
    try:
        assert f"?token={token}" in s.banner
        assert _get(s.url + "/")[0] == 403
        assert _get(s.url + "/?token=wrong-token-123")[0] == 403
        assert _get(s.url + f"/?token={token}")[0] == 200
    finally:
        s.stop()


def test_bad_data_dir_exits_2_before_serving(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    done = subprocess.run([sys.executable, "-m", "cli", "serve", "--data-dir", str(blocker),
                           "--port", str(_free_port())], cwd=REPO, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 2 and "is not a folder" in done.stderr
    assert "Traceback" not in done.stderr


# --- the whole path in a browser --------------------------------------------------------

def _browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    profile = tempfile.mkdtemp(prefix="plan-lift-selenium-")
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", f"--user-data-dir={profile}",
                 "--use-gl=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1100,900"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_page_load_timeout(60)
    return driver, profile


@pytest.mark.skipif(CHROMIUM is None or CHROMEDRIVER is None,
                    reason="needs Debian's 'chromium' and 'chromium-driver' (.ci/run installs "
                           "them)")
def test_a_coach_plans_case_elbow_in_a_browser_while_another_lifter_is_planned(server):
    from PIL import Image
    import io
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select, WebDriverWait
    lifter = yaml.safe_load((EXAMPLES / "case-elbow.yaml").read_text())
    other = {"name": "second-lifter", "body_mass_kg": 90, "upper_arm_m": 0.33,
             "forearm_m": 0.27, "biacromial_m": 0.42}
    # Another user submits at the same moment: each gets its own plan. Theirs is a dumbbell
    # bench (no chest start: no start-pose bisections, no held-pitch start), still a full
    # plan with its grip curve and figures: 10.9 s of CPU against 16.3 s for the flat bench
    # (second-lifter, Model B, load 6-7), CPU that case-elbow's plan, which the browser
    # waits for, shared its two cores with (this test: 130 s at load 8).
    status, headers, _ = _post(server.url, {**_form_values(other), "exercise": "dumbbell-bench"})
    assert status == 303
    other_path = headers["Location"]
    driver, profile = _browser()
    try:
        driver.get(server.url + "/")
        for key, value in lifter.items():
            element = driver.find_element(By.ID, key)
            if element.tag_name == "select":
                Select(element).select_by_value(str(value))
            else:
                element.clear()
                element.send_keys(str(value))
        driver.find_element(By.ID, "submit").click()
        WebDriverWait(driver, PLAN_TIMEOUT_S, poll_frequency=1).until(
            lambda d: d.find_elements(By.ID, "facts") or "No plan:" in d.page_source)
        plan_url = driver.current_url
        facts = driver.find_element(By.ID, "facts").text
        plan = json.loads(_get(plan_url + "/files/plan.json")[1])
        assert plan["subject"]["name"] == "case-elbow"
        assert plan["subject"]["body_mass_kg"] == lifter["body_mass_kg"]
        assert f"Grip {plan['grip_width_cm']:.0f} cm" in facts
        assert f"{plan['path_deviation_cm']:.1f} cm" in facts
        table = driver.find_element(By.ID, "efforts").text
        assert f"{plan['effort_Nms']['elbow']:.2f}" in table
        # The animation, drawn: a WebGL canvas whose pixels vary.
        driver.switch_to.frame(driver.find_element(By.ID, "animation"))
        canvas = WebDriverWait(driver, 30).until(lambda d: d.find_element(By.TAG_NAME, "canvas"))
        time.sleep(1.0)
        pixels = np.asarray(Image.open(io.BytesIO(canvas.screenshot_as_png)).convert("RGB"),
                            float)
        assert pixels.std() > 20, "the animation canvas is blank"
        driver.switch_to.default_content()
        for name in ("grip_curve", "torque_capacity"):
            assert driver.find_element(By.CSS_SELECTOR, f'img[src$="{name}.png"]')
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)
    _wait_done(server, other_path)
    second = json.loads(_get(server.url + other_path + "/files/plan.json")[1])
    assert second["subject"]["name"] == "second-lifter" and second["subject"]["body_mass_kg"] == 90
    assert second["grip_width_cm"] != plan["grip_width_cm"]
    assert second["settings"]["exercise"]["name"] == "dumbbell-bench" and second["grip_curve"]
    status, home = _get(server.url + "/")
    assert "case-elbow" in home and "second-lifter" in home     # kept and listed
