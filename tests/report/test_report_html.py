"""The HTML report in a real browser: headless Chromium driven over the DevTools protocol.

No selenium: Chromium is started with ``--remote-debugging-pipe`` and spoken to through
file descriptors 3 (commands) and 4 (answers), NUL-separated JSON.  The test skips when
no Chromium is installed, unless ``RBTOOLS_REQUIRE_CHROMIUM=1`` (set by ``.ci/run``,
which installs it) makes that a failure.
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import re
import select
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

from rbtools.report import core

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "chrome")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
)
TIMEOUT = 90.0  # s, per answer: a wedged browser fails the test instead of hanging it


def _browser() -> str | None:
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    return None


class Chromium:
    """A headless Chromium with the DevTools protocol on a pipe."""

    def __init__(self, exe: str):
        self.profile = tempfile.mkdtemp(prefix="rbtools-chromium-")
        self._log = open(os.path.join(self.profile, "stderr.log"), "wb")  # noqa: SIM115
        to_child_r, self._to_child_w = os.pipe()
        self._from_child_r, from_child_w = os.pipe()
        # the child's ends become its fds 3 and 4: first moved to high close-on-exec
        # numbers so the dup2 in the child cannot clobber one with the other; dup2 makes
        # 3 and 4 inheritable, and close_fds=False keeps them (pass_fds would try to
        # mark fds 3 and 4 of the parent, which may not exist)
        hi_r = fcntl.fcntl(to_child_r, fcntl.F_DUPFD_CLOEXEC, 100)
        hi_w = fcntl.fcntl(from_child_w, fcntl.F_DUPFD_CLOEXEC, 100)
        os.close(to_child_r)
        os.close(from_child_w)

        def child():
            os.dup2(hi_r, 3)
            os.dup2(hi_w, 4)

        self.proc = subprocess.Popen(
            [exe, *FLAGS, f"--user-data-dir={self.profile}", "--remote-debugging-pipe"],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=self._log,  # a file: a full pipe would block the browser
            preexec_fn=child,
            close_fds=False,
        )
        os.close(hi_r)
        os.close(hi_w)
        self._buf = b""
        self._id = 0

    def send(self, method: str, params: dict | None = None, session: str | None = None):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._to_child_w, json.dumps(msg).encode() + b"\0")
        want = self._id
        deadline = time.monotonic() + TIMEOUT
        while True:
            while b"\0" not in self._buf:
                left = deadline - time.monotonic()
                ready, _, _ = select.select([self._from_child_r], [], [], max(left, 0))
                if not ready:
                    raise TimeoutError(f"no answer from Chromium to {method}")
                chunk = os.read(self._from_child_r, 1 << 16)
                if not chunk:
                    self._log.flush()
                    log = Path(self.profile, "stderr.log").read_bytes()
                    err = log.decode(errors="replace")[-2000:]
                    raise RuntimeError(f"Chromium closed the pipe during {method}: {err}")
                self._buf += chunk
            raw, self._buf = self._buf.split(b"\0", 1)
            answer = json.loads(raw)
            if answer.get("id") == want:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer["result"]

    def open(self, url: str) -> str:
        """A new tab at ``url``; returns its session id."""
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})[
            "sessionId"
        ]
        self.send("Page.enable", session=session)
        self.send("Page.navigate", {"url": url}, session=session)
        return session

    def evaluate(self, session: str, expression: str):
        res = self.send(
            "Runtime.evaluate",
            {"expression": expression, "awaitPromise": True, "returnByValue": True},
            session=session,
        )
        if "exceptionDetails" in res:
            raise RuntimeError(f"page script failed: {res['exceptionDetails']}")
        return res["result"].get("value")

    def close(self):
        try:
            self.send("Browser.close")
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        for fd in (self._to_child_w, self._from_child_r):
            try:
                os.close(fd)
            except OSError:
                pass
        self._log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


LOADED = """
new Promise(resolve => {
  const done = () => Promise.all(Array.from(document.images).map(img => img.complete
      ? null : new Promise(r => { img.onload = r; img.onerror = r; })))
    .then(() => resolve(JSON.stringify({
      ready: document.readyState,
      title: document.title,
      summary: (document.getElementById('summary') || {}).innerText || null,
      images: Array.from(document.images).map(i => ({src: i.getAttribute('src'),
        ok: i.complete && i.naturalWidth > 0, w: i.naturalWidth, h: i.naturalHeight})),
      errata: Array.from(document.querySelectorAll('a.erratum'))
        .map(a => a.getAttribute('href')),
      tables: document.querySelectorAll('table').length,
      coverage: !!document.getElementById('coverage'),
    })));
  if (document.readyState === 'complete') done(); else addEventListener('load', done);
})
"""

IDS = """
new Promise(resolve => {
  const done = () => resolve(JSON.stringify(Array.from(document.querySelectorAll('[id]'))
    .map(e => e.id)));
  if (document.readyState === 'complete') done(); else addEventListener('load', done);
})
"""


@pytest.fixture(scope="module")
def browser():
    exe = _browser()
    if exe is None:
        reason = (
            "Chromium is not installed (apt-get install chromium chromium-driver; "
            ".ci/run does this)"
        )
        if os.environ.get("RBTOOLS_REQUIRE_CHROMIUM") == "1":
            pytest.fail(reason + " but RBTOOLS_REQUIRE_CHROMIUM=1")
        pytest.skip(reason)
    b = Chromium(exe)
    try:
        yield b
    finally:
        b.close()


@pytest.fixture(scope="module")
def report(paper_report) -> Path:
    rep = paper_report
    assert not rep.failed, f"sections failed: {rep.failed}"
    return rep.out


def _wait_loaded(browser, session, script, tries=50):
    for _ in range(tries):  # navigation may not have started when the first call runs
        value = browser.evaluate(session, script)
        if value is not None:
            data = json.loads(value)
            if not isinstance(data, dict) or data.get("title"):
                return data
        time.sleep(0.1)
    raise AssertionError("the page never finished loading")


def test_report_page_loads_with_summary_and_images(browser, report):
    session = browser.open((report / "index.html").as_uri())
    page = _wait_loaded(browser, session, LOADED)
    assert page["ready"] == "complete"
    assert page["title"] == "rbtools reproduction report"
    assert page["summary"] and "compared values match the paper" in page["summary"]
    assert page["coverage"] and page["tables"] >= 3
    assert page["images"], "no images on the page"
    broken = [i["src"] for i in page["images"] if not i["ok"]]
    assert not broken, f"images that do not load: {broken}"
    assert all(i["w"] >= 200 and i["h"] >= 150 for i in page["images"])
    shot = browser.send("Page.captureScreenshot", {"format": "png"}, session=session)
    png = base64.b64decode(shot["data"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000


def test_erratum_links_land_on_an_anchor(browser, report):
    session = browser.open((report / "index.html").as_uri())
    page = _wait_loaded(browser, session, LOADED)
    anchors = {h.split("#", 1)[1] for h in page["errata"]}
    assert all(h.startswith("errata.html#") for h in page["errata"])
    s2 = browser.open((report / "errata.html").as_uri())
    for _ in range(50):
        ids = json.loads(browser.evaluate(s2, IDS) or "[]")
        if ids:
            break
        time.sleep(0.1)
    assert anchors <= set(ids), f"erratum anchors missing on errata.html: {anchors - set(ids)}"


ANCHORS = """
new Promise(resolve => {
  const done = async () => {
    const ids = new Set(Array.from(document.querySelectorAll('[id]')).map(e => e.id));
    const toc = Array.from(document.querySelectorAll('#toc a')).map(a => a.getAttribute('href'));
    const cov = Array.from(document.querySelectorAll('table'))
      .filter(t => t.querySelector('th') && t.querySelector('th').innerText === 'paper')
      .flatMap(t => Array.from(t.querySelectorAll('td a')).map(a => a.getAttribute('href')));
    const landed = [];
    for (const href of toc) {  // follow each link of the table of contents
      location.hash = href;
      await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
      const el = document.getElementById(href.slice(1));
      const top = el ? el.getBoundingClientRect().top : null;
      landed.push({href, found: !!el, top, inView: el !== null && top >= -1
        && top < innerHeight, target: document.querySelector(':target') === el});
    }
    resolve(JSON.stringify({
      title: document.title,
      toc, cov, landed,
      missing: toc.concat(cov).filter(h => h.startsWith('#') && !ids.has(h.slice(1))),
      figures: Array.from(document.querySelectorAll('figure[id]')).map(f => ({id: f.id,
        src: f.querySelector('img').getAttribute('src'),
        ok: f.querySelector('img').complete && f.querySelector('img').naturalWidth > 0})),
      tableAnchors: Array.from(document.querySelectorAll('[id^="tab-"]')).length,
      tables: document.querySelectorAll('table').length,
      folded: Array.from(document.querySelectorAll('details')).map(d => ({open: d.open,
        rows: d.querySelectorAll('tbody tr').length})),
    }));
  };
  if (document.readyState === 'complete') done(); else addEventListener('load', done);
})
"""


def test_anchors_exist_and_toc_links_land(browser, report):
    """Every entry of the table of contents (sections, tables, figures) lands on its
    anchor; the coverage table links only anchors of the page; figures are SVG."""
    session = browser.open((report / "index.html").as_uri())
    _wait_loaded(browser, session, LOADED)  # images loaded
    page = _wait_loaded(browser, session, ANCHORS)
    md = (report / "index.md").read_text()
    n_md_tables = core.markdown_tables(md)
    assert page["tables"] == n_md_tables
    assert page["tableAnchors"] + 1 == n_md_tables  # + the coverage table's "coverage"
    n_figs = len(re.findall(r"!\[[^\]]*\]\(figures/", md))
    assert len(page["figures"]) == n_figs > 0
    assert all(f["id"].startswith("fig-") and f["src"].endswith(".svg") for f in page["figures"])
    assert all(f["ok"] for f in page["figures"]), [f for f in page["figures"] if not f["ok"]]
    toc = page["toc"]
    assert sum(h.startswith("#tab-") for h in toc) + 1 == n_md_tables
    assert sum(h.startswith("#fig-") for h in toc) == n_figs
    assert not page["missing"], page["missing"]
    assert any(h.startswith("#tab-") for h in page["cov"]), "coverage rows link no table"
    bad = [x for x in page["landed"] if not (x["found"] and x["inView"] and x["target"])]
    assert not bad, f"TOC links that do not land: {bad[:5]}"
    assert page["folded"] and all(f["rows"] > core.LONG_TABLE_ROWS for f in page["folded"])
    assert [f["open"] for f in page["folded"]].count(True) == 1  # the coverage table


def test_errata_page_renders_its_tables(browser, report):
    session = browser.open((report / "errata.html").as_uri())
    for _ in range(50):
        value = browser.evaluate(
            session,
            "document.readyState === 'complete' ? JSON.stringify({tables: "
            "document.querySelectorAll('table').length, e20: !!document.getElementById('e20'),"
            " text: document.body.innerText}) : null",
        )
        if value:
            break
        time.sleep(0.1)
    page = json.loads(value)
    assert page["tables"] == core.markdown_tables(core.ERRATA_MD.read_text()) > 0
    assert page["e20"] and "|---|" not in page["text"] and "**" not in page["text"]
