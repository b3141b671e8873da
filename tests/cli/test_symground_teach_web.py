"""The teaching page in a real browser: Debian's headless Chromium driven by selenium through
its chromedriver (no browser is downloaded), against ``python -m symground teach --web``
started as a user starts it. CI installs chromium (``.ci/run``); there these tests fail rather
than skip when it is missing."""

import http.client
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest

from symground.grounding import GroundedSymbol
from tests.processes import as_from_a_terminal
from worlds import PoolRequest, sample_pool, write_pool

selenium = pytest.importorskip("selenium")
from selenium import webdriver  # noqa: E402
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
WAIT = 20  # seconds a page may take to show a change (a loaded machine)
STOP_WAIT = 20  # seconds a stopped server may take to exit (it lets a request in flight end)


@pytest.fixture(scope="module")
def browser():
    if not (CHROMIUM and DRIVER):
        message = "chromium and chromedriver are not installed (apt-get install chromium " \
                  "chromium-driver)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1100,800"):
        options.add_argument(flag)
    driver = webdriver.Chrome(options=options, service=Service(DRIVER))
    yield driver
    driver.quit()


@pytest.fixture(scope="module")
def pool(tmp_path_factory):
    path = tmp_path_factory.mktemp("pool") / "pool.jsonl"
    write_pool(sample_pool(PoolRequest(count=12, n_objects=2, seed=1)).scenes, path)
    return path


class Server:
    """``python -m symground teach --web`` on a free port, started as the README starts it (a
    relative session folder, from the folder it is in) and read as a user reads it."""

    def __init__(self, session: Path, pool: Path, queries: int = 4, flags: tuple = (),
                 env: dict | None = None) -> None:
        self.session = session
        self.process = subprocess.Popen(
            [sys.executable, "-m", "symground", "teach", "--symbol", "on", "--web",
             "--no-browser", "--port", "0", "--session", session.name, "--pool", str(pool),
             "--queries", str(queries), *flags],
            cwd=session.parent, env={**os.environ, **(env or {})},
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            preexec_fn=as_from_a_terminal)
        self.url = self.process.stdout.readline().strip()  # the first line: the address
        if not self.url:  # the server ended before it printed its address: say why
            self.process.wait(timeout=STOP_WAIT)
            raise AssertionError(f"the server exited ({self.process.returncode}): "
                                 f"{self.process.stderr.read()}")
        assert self.url.startswith("http://") and "/?token=" in self.url, self.url
        parts = urlsplit(self.url)
        self.host, self.port, self.token = parts.hostname, parts.port, parts.query[6:]

    def request(self, method: str, path: str, body=None, token: bool = True):
        """(status, decoded JSON or text) of a raw request, the path sent as written."""
        connection = http.client.HTTPConnection(self.host, self.port, timeout=WAIT)
        headers = {"Content-Type": "application/json"}
        if token:
            headers["X-Token"] = self.token
        connection.request(method, path, None if body is None else json.dumps(body), headers)
        response = connection.getresponse()
        data = response.read()
        try:
            return response.status, json.loads(data)
        except ValueError:  # a picture
            return response.status, data

    def stop(self, sig=signal.SIGTERM) -> tuple[int, str]:
        self.process.send_signal(sig)
        self.out, err = self.process.communicate(timeout=STOP_WAIT)
        return self.process.returncode, err

    def answers(self) -> list:
        lines = (self.session / "answers.jsonl").read_text().splitlines()
        return [json.loads(line)["answer"] for line in lines]


@pytest.fixture
def server(tmp_path, pool):
    started = []

    def start(queries: int = 4, **options) -> Server:
        started.append(Server(tmp_path / "session", pool, queries, **options))
        return started[-1]

    yield start
    for s in started:
        if s.process.poll() is None:
            s.stop()


def text(driver, element_id: str) -> str:
    return driver.find_element(By.ID, element_id).text


def wait_for(driver, element_id: str, words: str) -> str:
    WebDriverWait(driver, WAIT).until(lambda d: words in text(d, element_id))
    return text(driver, element_id)


def press(driver, key: str) -> None:
    driver.find_element(By.TAG_NAME, "body").send_keys(key)


def test_answering_with_clicks_and_keys_saves_and_learns(browser, server):
    """Catches: keys not bound (y, n, u), buttons without the accessible names Yes, No, Skip,
    Undo, answers not written to answers.jsonl as they come, an Undo that changes the page
    but not the file, symbol.json not saved after each answer, and progress or learning
    text that does not follow the answers."""
    s = server(queries=4)
    browser.get(s.url)
    wait_for(browser, "progress", "0 answers so far")
    assert "this sitting: 0 of 4 questions" in text(browser, "progress")
    names = [b.accessible_name for b in browser.find_elements(By.CSS_SELECTOR, ".answers button")]
    assert names == ["Yes", "No", "Skip", "Undo"]
    first = text(browser, "question")
    assert first.startswith("Is the ") and " on the " in first and first.endswith("?")
    assert browser.find_element(By.ID, "scene").get_attribute("naturalWidth") == "480"
    before = text(browser, "uncertainty")

    browser.find_element(By.ID, "yes").click()
    wait_for(browser, "progress", "1 answer so far (1 yes, 0 no, 0 skipped)")
    assert s.answers() == [True]
    assert GroundedSymbol.load(s.session / "symbol.json").n_examples == 1
    assert text(browser, "uncertainty") != before
    second = text(browser, "atom")

    press(browser, "n")
    wait_for(browser, "progress", "2 answers so far (1 yes, 1 no, 0 skipped)")
    assert s.answers() == [True, False]
    assert "this sitting: 2 of 4 questions" in text(browser, "progress")

    browser.find_element(By.ID, "undo").click()
    wait_for(browser, "progress", "1 answer so far")
    assert s.answers() == [True]
    assert GroundedSymbol.load(s.session / "symbol.json").n_examples == 1
    assert text(browser, "atom") == second  # the undone question is asked again

    press(browser, "y")
    wait_for(browser, "progress", "2 answers so far (2 yes, 0 no, 0 skipped)")
    assert s.answers() == [True, True]
    symbol = GroundedSymbol.load(s.session / "symbol.json")
    assert list(symbol.model.y) == [1, 1]
    press(browser, "s")
    wait_for(browser, "progress", "2 answers so far (2 yes, 0 no, 1 skipped)")
    assert s.answers() == [True, True, None]
    press(browser, "u")
    wait_for(browser, "progress", "0 skipped")
    assert s.answers() == [True, True]


def test_a_reload_and_a_restart_resume_and_sigterm_stops_cleanly(browser, server):
    """Catches a server that keeps answers in memory only (a restart forgets them), a page
    that starts over on reload, a question that changes on reload, and a server that a
    SIGTERM leaves running or stops with a traceback."""
    s = server(queries=3)
    browser.get(s.url)
    wait_for(browser, "progress", "0 answers so far")
    press(browser, "y")
    wait_for(browser, "progress", "1 answer so far")
    press(browser, "n")
    wait_for(browser, "progress", "2 answers so far")
    asked = text(browser, "atom")
    browser.refresh()
    wait_for(browser, "progress", "2 answers so far")
    assert text(browser, "atom") == asked
    status, err = s.stop(signal.SIGTERM)
    assert status in (0, 143) and "Traceback" not in err, err
    again = server(queries=3)  # a new token: the old page's is refused
    assert again.url != s.url
    browser.get(again.url)
    wait_for(browser, "progress", "2 answers so far")
    assert "this sitting: 0 of 3 questions" in text(browser, "progress")
    assert text(browser, "atom") == asked
    press(browser, "y")
    wait_for(browser, "progress", "3 answers so far")
    assert again.answers() == [True, False, True]
    status, err = again.stop(signal.SIGINT)
    assert status in (0, 130) and "Traceback" not in err, err


def test_two_tabs_cannot_answer_one_question_twice(browser, server):
    """Catches a server that records an answer to a question other than the current one (a
    stale tab: the files would hold two answers to one question), a page that does not show
    the refusal and the current question, and an undo from a tab that saw other answers.
    (Simultaneous requests rarely race here; the lock itself is tested in
    tests/symground/web/test_sitting.py.)"""
    s = server(queries=10)
    browser.get(s.url)
    wait_for(browser, "progress", "0 answers so far")
    first_tab = browser.current_window_handle
    browser.switch_to.new_window("tab")
    browser.get(s.url)
    wait_for(browser, "progress", "0 answers so far")
    second_tab = browser.current_window_handle
    browser.switch_to.window(first_tab)
    press(browser, "y")
    wait_for(browser, "progress", "1 answer so far")
    browser.switch_to.window(second_tab)
    press(browser, "n")  # this tab still shows question 1
    wait_for(browser, "status", "not the one asked now")
    wait_for(browser, "progress", "1 answer so far")  # it now shows the current state
    assert s.answers() == [True]
    browser.close()
    browser.switch_to.window(first_tab)

    status, state = s.request("GET", "/api/state")
    key = state["question"]["key"]
    results = []

    def answer():
        results.append(s.request("POST", "/api/answer", {"question": key, "answer": "no"})[0])
    threads = [threading.Thread(target=answer) for _ in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(results) == [200] + [409] * 5
    assert s.answers() == [True, False]
    status, _ = s.request("POST", "/api/undo", {"records": 5})  # a tab that saw other answers
    assert status == 409 and s.answers() == [True, False]


def test_requests_without_the_token_or_outside_the_session_are_refused(server):
    """Catches a token checked only on the page (not the API or the files), files served by
    joining the path unchecked, bad requests answered with a traceback or a 500, and a body
    sent in chunks let past the size limit (it was cut at the limit and refused as no JSON)."""
    s = server()
    assert s.request("GET", "/", token=False)[0] == 401
    assert s.request("GET", "/api/state", token=False)[0] == 401
    assert s.request("POST", "/api/answer", {"question": "0:o1,o2", "answer": "yes"},
                     token=False)[0] == 401
    assert s.request("GET", f"/api/state?token={s.token}x", token=False)[0] == 403
    assert s.request("GET", "/assets/teach.js", token=False)[0] == 401
    assert s.request("GET", "/assets/teach.js")[0] == 200
    assert s.request("GET", f"/?token={s.token}", token=False)[0] == 200
    status, state = s.request("GET", "/api/state")
    picture = state["question"]["image"]
    assert s.request("GET", f"/{picture}")[0] == 200
    assert s.request("GET", f"/{picture}", token=False)[0] == 401
    for trick in ("/files/../pool.jsonl", "/files/..%2fpool.jsonl", "/files/%2e%2e/pool.jsonl",
                  "/files//etc/passwd", "/files/../../../../etc/passwd"):
        status, body = s.request("GET", trick)
        assert status == 404 and "Traceback" not in str(body), (trick, status, body)
    for body, expected in (({"question": "99:o1,o9", "answer": "yes"}, 404),
                           ({"question": state["question"]["key"], "answer": "maybe"}, 400),
                           ({"question": 3}, 400), ([1, 2], 400), ({"records": "x"}, 400)):
        path = "/api/undo" if "records" in body else "/api/answer"
        status, reply = s.request("POST", path, body)
        assert status == expected and "error" in reply, (body, status, reply)
    assert s.request("POST", "/api/undo", {})[0] == 409  # nothing to undo
    connection = http.client.HTTPConnection(s.host, s.port, timeout=WAIT)
    chunks = iter([b'{"question": "', b"x" * 70000, b'", "answer": "yes"}'])
    connection.request("POST", "/api/answer", chunks, {"X-Token": s.token,
                                                       "Content-Type": "application/json"},
                       encode_chunked=True)
    assert connection.getresponse().status == 413  # a body in chunks is limited as well
    assert s.request("DELETE", "/api/state")[0] == 405
    assert (s.session / "answers.jsonl").exists() is False
    status, err = s.stop()
    assert "Traceback" not in err


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_connection_without_a_request_does_not_keep_the_server_running(server, sig):
    """A browser opens connections ahead of its requests (Chromium preconnects), and the
    server's thread for such a connection waits for a request line. Catches a server that,
    when stopped, waits for that thread to end (socketserver's ``block_on_close``): it would
    wait for the browser, that is, for ever."""
    import socket
    import time

    s = server()
    idle = socket.create_connection((s.host, s.port), timeout=WAIT)
    try:
        time.sleep(0.5)  # the server has accepted it and a thread waits on it
        status, err = s.stop(sig)
    finally:
        idle.close()
    assert status in (0, 130, 143) and "Traceback" not in err, err


def _status(host: str, port: int, token: str) -> int:
    connection = http.client.HTTPConnection(host, port, timeout=WAIT)
    connection.request("GET", "/api/state", headers={"X-Token": token})
    return connection.getresponse().status


def test_a_stop_before_any_answer_names_no_file_that_does_not_exist(server):
    """Catches a stop message that names answers.jsonl and symbol.json although nothing was
    answered (neither file exists)."""
    s = server()
    status, err = s.stop()
    assert status in (0, 143) and "Traceback" not in err, err
    assert "No answer was given" in s.out and "answers.jsonl" not in s.out
    assert not (s.session / "answers.jsonl").exists()


def test_every_network_hosts_print_an_address_to_open_and_listen_on_both_families(server):
    """Catches http://0.0.0.0:... printed as the address to open, no word of how another
    machine reaches the page, and --host :: listening on IPv6 only (an IPv4 browser could
    not connect)."""
    import socket

    wildcard = server(flags=("--host", "0.0.0.0"))
    assert wildcard.url.startswith("http://127.0.0.1:"), wildcard.url
    assert _status("127.0.0.1", wildcard.port, wildcard.token) == 200
    _, err = wildcard.stop()
    assert f"http://{socket.gethostname()}:{wildcard.port}/?token=" in err
    both = server(flags=("--host", "::"))
    assert both.url.startswith("http://[::1]:"), both.url
    assert _status("::1", both.port, both.token) == 200
    assert _status("127.0.0.1", both.port, both.token) == 200


def test_a_kept_token_lets_an_open_page_go_on_after_a_restart(server):
    """Catches a token that cannot be kept across restarts (an open tab then says "wrong
    token"), and a kept token that does not replace the random one."""
    kept = "kept-token-of-this-test-0123"
    first = server(env={"SYMGROUND_TOKEN": kept})
    assert first.token == kept
    first.stop()
    again = server(flags=("--token", kept + "x"))
    assert again.token == kept + "x"
    assert _status(again.host, again.port, kept) == 403
    again.stop()
    third = server(env={"SYMGROUND_TOKEN": kept})
    assert third.url.replace(str(third.port), "PORT") == first.url.replace(str(first.port),
                                                                           "PORT")
    assert _status(third.host, third.port, kept) == 200


def test_earlier_answers_are_listed_changed_on_the_page_and_exported(browser, server):
    """Catches a page without the list of earlier answers, a change made in the list that
    does not reach answers.jsonl, the keys y and n taken by the page while a menu of the list
    has the focus (they would answer the current question), a rate whose baseline is not
    explained, and an export link that does not download the session's answers."""
    from selenium.webdriver.support.ui import Select

    s = server(queries=4)
    browser.get(s.url)
    wait_for(browser, "progress", "0 answers so far")
    assert "says no to everything" in text(browser, "rate")
    press(browser, "y")
    wait_for(browser, "progress", "1 answer so far")
    press(browser, "n")
    wait_for(browser, "progress", "2 answers so far (1 yes, 1 no")
    records = [json.loads(line) for line in (s.session / "answers.jsonl").read_text().splitlines()]
    atoms = [f"on({', '.join(r['grounding'])})" for r in records]
    items = browser.find_elements(By.CSS_SELECTOR, "#history li")
    assert [i.text.split(":")[0] for i in items] == [
        f"scene {r['scene']}, {atom}" for r, atom in zip(records, atoms, strict=True)]
    assert all(i.find_element(By.LINK_TEXT, "picture") for i in items)
    Select(browser.find_element(By.ID, "record-0")).select_by_value("no")
    wait_for(browser, "progress", "2 answers so far (0 yes, 2 no")
    assert s.answers() == [False, False]
    browser.find_element(By.ID, "record-1").send_keys("y")  # the menu's key, not the page's
    wait_for(browser, "progress", "(1 yes, 1 no")
    assert s.answers() == [False, True]
    # the list was drawn anew: its menu keeps the focus, so the next key is the menu's too
    assert browser.switch_to.active_element.get_attribute("id") == "record-1"
    browser.switch_to.active_element.send_keys("y")
    assert "2 answers so far" in text(browser, "progress") and s.answers() == [False, True]
    link = browser.find_element(By.ID, "export").get_attribute("href")
    status, body = s.request("GET", urlsplit(link).path)
    assert status == 200
    assert body.decode().splitlines()[1:] == [
        f"{n},{r['scene']},{' '.join(r['grounding'])},\"{atom}\",{word}"
        for n, r, atom, word in zip((1, 2), records, atoms, ("no", "yes"), strict=True)]
