"""Every result's 3-D page in a real browser: headless Chromium (Debian's ``chromium``, WebGL in
software by SwiftShader), driven by Playwright, opens each page of ``results/*.json`` (made by
``cdts.view_page``, as ``cdts view`` makes it) from disk. A test fails on any console error or
uncaught exception, on a blank drawing (pixel statistics of a screenshot), when moving the slider
does not move the arms (two screenshots differ), when the Pandas are not drawn from their meshes
by WebGL or stand elsewhere than the result's joint positions, and when the legend lacks the
arms, the axes or the grid's scale. With ``CDTS_UPDATE_SCREENSHOTS=1`` the screenshots go to
``results/<name>.png`` (the book shows them)."""

import glob
import io
import json
import os

import numpy as np
import pytest

import cdts

REQUIRED = bool(os.environ.get("CDTS_REQUIRE_BROWSER"))
playwright = pytest.importorskip("playwright.sync_api") if not REQUIRED else __import__("playwright.sync_api").sync_api
Image = pytest.importorskip("PIL.Image") if not REQUIRED else __import__("PIL.Image").Image
CHROMIUM = "/usr/bin/chromium"
if not REQUIRED and not os.path.exists(CHROMIUM):
    pytest.skip("no Chromium at /usr/bin/chromium", allow_module_level=True)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RESULTS = sorted(p for p in glob.glob(os.path.join(ROOT, "results", "*.json")) if '"view"' in open(p).read())
# Chromium as root in a container, offline: no sandbox, WebGL by SwiftShader on the CPU (not
# --disable-gpu, which takes WebGL away), no network.
ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync", "--disable-quic"]
#: Triangles of one Panda's meshes, at least (core/robots/meshes/panda: 8,710 with both fingers).
PANDA_TRIANGLES = 8000


@pytest.fixture(scope="module")
def browser():
    with playwright.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


def pixels(png):
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float)


def test_there_are_pages_to_test():
    names = {os.path.basename(p)[:-5] for p in RESULTS}
    assert {"reach-point", "balance-plate", "three-arm-circle", "balance-plate-mujoco"} <= names, names


@pytest.mark.parametrize("result", RESULTS, ids=lambda p: os.path.basename(p)[:-5])
def test_the_page_renders_and_moves(browser, result, tmp_path):
    name = os.path.basename(result)[:-5]
    html = cdts.view_page(open(result).read())
    assert len(html.encode()) <= 2 * 1024 * 1024, "a page is at most 2 MB"
    page_path = tmp_path / f"{name}.html"
    page_path.write_text(html)
    page = browser.new_page(viewport={"width": 1000, "height": 650})
    errors = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(page_path.as_uri())
    page.wait_for_function("window.cdtsView !== undefined")
    frames = page.evaluate("window.cdtsView.frames()")
    assert frames >= 2, f"{name}: {frames} frames"
    check_meshes_and_legend(page, name)
    canvas = page.locator("#stage")
    first = canvas.screenshot()
    # The slider as a user moves it: to the last frame.
    page.fill("#frame", str(frames - 1))
    page.wait_for_timeout(50)
    assert page.evaluate("window.cdtsView.frame()") == frames - 1
    last = canvas.screenshot()
    a, b = pixels(first), pixels(last)
    background = np.array([247, 247, 245], dtype=float)
    drawn = np.abs(a - background).sum(axis=2) > 30
    assert drawn.mean() > 0.01, f"{name}: the canvas is blank ({drawn.mean():.4f} of it drawn)"
    assert a.std() > 5.0, f"{name}: no contrast ({a.std():.2f})"
    changed = (np.abs(a - b).sum(axis=2) > 30).mean()
    assert changed > 0.001, f"{name}: the slider did not move the arms ({changed:.5f} of the pixels changed)"
    assert not errors, f"{name}: {errors}"
    if os.environ.get("CDTS_UPDATE_SCREENSHOTS"):
        page.fill("#frame", str(frames - 1))
        page.screenshot(path=os.path.join(ROOT, "results", f"{name}.png"))
    page.close()


def check_meshes_and_legend(page, name):
    """Every scene: WebGL draws each arm's meshes where the result's joint positions are (the
    page's own kinematics from the frames' joint values, at the first and the last frame), and
    the legend names the arms, the axes and the grid's scale."""
    for scene in range(page.evaluate("window.cdtsView.scenes()")):
        page.evaluate(f"window.cdtsView.setScene({scene})")
        label = f"{name}, scene {scene}"
        assert page.evaluate("window.cdtsView.renderer()") == "webgl", f"{label}: not drawn by WebGL"
        arms = page.evaluate("window.cdtsView.legend().filter(t => t.startsWith('arm ')).length")
        assert arms >= 2, f"{label}: the legend has {arms} arms"
        meshes, drawn = page.evaluate("[window.cdtsView.meshTriangles(), window.cdtsView.triangles()]")
        assert meshes >= arms * PANDA_TRIANGLES, f"{label}: {meshes} triangles of meshes for {arms} arms"
        # The camera sees most of them (the rest is outside the frame).
        assert drawn >= 0.5 * meshes, f"{label}: {drawn} of {meshes} triangles drawn"
        legend = page.evaluate("window.cdtsView.legend()")
        assert "arm 1 (Panda)" in legend and any("axes" in t for t in legend), f"{label}: {legend}"
        assert "ground grid: 100 mm squares" in legend, f"{label}: {legend}"
        for frame in [0, page.evaluate("window.cdtsView.frames()") - 1]:
            page.evaluate(f"window.cdtsView.setFrame({frame})")
            for arm in range(arms):
                points = np.array(page.evaluate(f"window.cdtsView.armPoints({arm})"))
                bodies = np.array(page.evaluate(f"window.cdtsView.bodyOrigins({arm})"))
                gap = np.abs(bodies - points[:len(bodies)]).max()
                assert len(bodies) == 8 and gap < 5e-4, f"{label}, frame {frame}, arm {arm}: meshes {gap:.2e} m off"
    page.evaluate("window.cdtsView.setScene(0)")


def test_without_webgl_the_canvas_draws(browser, tmp_path):
    """The fallback: with ?renderer=canvas (as without WebGL) the page paints capsules, the
    legend stays."""
    result = next(p for p in RESULTS if p.endswith("reach-point.json"))
    path = tmp_path / "reach-point.html"
    path.write_text(cdts.view_page(open(result).read()))
    page = browser.new_page(viewport={"width": 800, "height": 500})
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(path.as_uri() + "?renderer=canvas&scene=1&frame=2")
    page.wait_for_function("window.cdtsView !== undefined")
    assert page.evaluate("[window.cdtsView.renderer(), window.cdtsView.scene(), window.cdtsView.frame()]") == ["canvas", 1, 2]
    shot = pixels(page.locator("#stage").screenshot())
    drawn = np.abs(shot - np.array([247, 247, 245], dtype=float)).sum(axis=2) > 30
    assert drawn.mean() > 0.01, f"the canvas is blank ({drawn.mean():.4f} of it drawn)"
    assert "arm 2 (Panda)" in page.evaluate("window.cdtsView.legend()")
    assert not errors, errors
    page.close()


def test_a_broken_page_is_seen(browser, tmp_path):
    """The checks can fail: a page whose data is not a view throws, and the test sees it."""
    html = cdts.view_page(open(RESULTS[0]).read()).replace('id="view-data">', 'id="view-data">{', 1)
    path = tmp_path / "broken.html"
    path.write_text(html)
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(path.as_uri())
    page.wait_for_timeout(100)
    assert errors, "a broken page raised nothing"
    page.close()


def test_view_page_refuses_a_result_without_view():
    with pytest.raises(ValueError, match="view"):
        cdts.view_page(json.dumps({"name": "x"}))
    with pytest.raises(ValueError, match="JSON"):
        cdts.view_page("not json")


HOSTILE = ["</script><script>window.injected = 1</script>", "<!--<script>", "<img src=x onerror=\"window.injected = 2\">",
           "{{DATA}}{{SCRIPT}}", "&amp; &lt;b&gt;"]


def test_hostile_strings_are_shown_as_text(browser, tmp_path):
    """Titles, scene names and labels that look like markup, script or template fields: the page
    runs, shows them literally, and runs nothing of theirs."""
    title = " ".join(HOSTILE)
    frames = [{"at": k, "arms": [[[0, 0, 0], [0.1 * k, 0, 0.5]]], "shapes": []} for k in range(3)]
    scenes = [{"name": s, "axis": "time", "frames": frames, "shapes": [], "markers": [{"at": 1, "label": s}]}
              for s in HOSTILE]
    html = cdts.view_page(json.dumps({"view": {"title": title, "scenes": scenes}}))
    path = tmp_path / "hostile.html"
    path.write_text(html)
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.goto(path.as_uri())
    page.wait_for_function("window.cdtsView !== undefined")
    assert page.evaluate("window.cdtsView.frames()") == 3
    assert page.evaluate("document.getElementById('title').textContent") == title
    assert page.title() == title
    options = page.evaluate("Array.from(document.querySelectorAll('#scene option')).map(o => o.textContent)")
    assert options == HOSTILE
    assert page.evaluate("window.injected") is None, "a string from the result ran as script"
    assert page.evaluate("document.querySelectorAll('img').length") == 0
    assert not errors, errors
    page.close()
