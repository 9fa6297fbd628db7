"""The web page in real headless Chromium (Debian's, driven by Playwright) against a real
``trustnav serve`` on loopback: what a person sees is checked against what the API says.

Screenshots go to ``$TRUSTNAV_SCREENSHOT_DIR`` (else the test's temporary directory).
"""

from __future__ import annotations

import os
import random
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from test_service_live import TOKEN, Server, start_server

from trustnav.data import bundled_map_path
from trustnav.errors import MapError
from trustnav.jsonio import read_json

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
]
DESKTOP = {"width": 1400, "height": 1000}
PHONE = {"width": 390, "height": 844}

if not CHROMIUM.exists():
    pytest.skip(
        "Debian's chromium is not installed (apt-get install chromium)", allow_module_level=True
    )
playwright_api = pytest.importorskip("playwright.sync_api")

OVERLAPS_JS = """() => {
  const boxes = [...document.querySelectorAll('#floor [data-box]')].map((node) => {
    const b = node.getBBox();
    const text = node.textContent || node.parentNode.textContent;
    return { text, x: b.x, y: b.y, w: b.width, h: b.height };
  });
  const pairs = [];
  const apart = (a, b) => a.x + a.w - 0.5 <= b.x || b.x + b.w - 0.5 <= a.x
    || a.y + a.h - 0.5 <= b.y || b.y + b.h - 0.5 <= a.y;
  boxes.forEach((a, i) => boxes.slice(i + 1).forEach((b) => {
    if (!apart(a, b)) pairs.push(`${a.text} / ${b.text}`);
  }));
  return { count: boxes.length, pairs };
}"""
"""Every label box on the plan (names, room names, the start's, stop badges): pairs that overlap."""

ROOM_NAMES_INSIDE_JS = """() => [...document.querySelectorAll('#floor .room-label')]
  .filter((label) => {
    const room = document.querySelector(`#rooms .room[data-id="${label.dataset.room}"]`);
    const b = label.getBBox();
    const corners = [[b.x, b.y], [b.x + b.width, b.y], [b.x, b.y + b.height],
      [b.x + b.width, b.y + b.height]];
    return !corners.every(([x, y]) => {
      const p = room.ownerSVGElement.createSVGPoint();
      p.x = x;
      p.y = y;
      return room.isPointInFill(p);
    });
  }).map((label) => label.textContent)"""
"""Room names whose box is not wholly inside their room's outline."""

CONTRAST_JS = """(selectors) => {
  const rgb = (text) => text.match(/[\\d.]+/g).slice(0, 3).map(Number);
  const channel = (v) => {
    const c = v / 255;
    return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };
  const lum = ([r, g, b]) => 0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b);
  const ratio = (a, b) => {
    const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p);
    return (x + 0.05) / (y + 0.05);
  };
  return selectors.map((s) => {
    const n = document.querySelector(s);
    if (!n) return [s, null];
    const style = getComputedStyle(n);
    const colour = n instanceof SVGElement ? style.fill : style.color;
    return [s, Math.round(ratio(rgb(colour), [255, 255, 255]) * 100) / 100];
  });
}"""
"""WCAG contrast of each selector's text colour against white (the page's backgrounds)."""


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    running = start_server(tmp_path_factory.mktemp("page"))
    yield running
    running.process.terminate()
    running.process.wait(timeout=10)


@pytest.fixture(scope="module")
def home() -> dict[str, Any]:
    data = read_json(bundled_map_path(), MapError, what="map")
    assert isinstance(data, dict)
    return data


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    with playwright_api.sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_FLAGS)
        yield launched
        launched.close()


@pytest.fixture
def shots(tmp_path: Path) -> Path:
    folder = Path(os.environ.get("TRUSTNAV_SCREENSHOT_DIR", tmp_path))
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@pytest.fixture
def api(server: Server) -> Iterator[httpx.Client]:
    with server.client() as client:
        yield client


def open_page(browser: Any, server: Server, viewport: dict[str, int] = DESKTOP) -> Any:
    page = browser.new_page(viewport=viewport)
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.errors = errors
    page.goto(server.url + "/", wait_until="networkidle")  # the page's script is attached
    page.fill("#token", TOKEN)
    page.click("#token-form button")
    page.wait_for_selector("#objects .object")
    return page


def send(page: Any, instruction: str) -> None:
    page.fill("#instruction", instruction)
    page.press("#instruction", "Enter")
    page.wait_for_selector("#result:not([hidden])")


def no_overlaps(page: Any) -> int:
    found = page.evaluate(OVERLAPS_JS)
    assert found["pairs"] == []
    return int(found["count"])


def generated_map(objects: int, seed: int = 11) -> dict[str, Any]:
    """A dense home nobody drew: 10 rooms of 5 x 4 m, objects placed at random inside them."""
    rng = random.Random(seed)
    kinds = """chair table lamp sofa bed desk plant shelf tv sink toilet oven microwave refrigerator
    wardrobe dresser mirror printer filing_cabinet coffee_machine nightstand armchair bookshelf
    window door trash_can washing_machine bathtub stool rug""".split()
    room_types = ["Kitchen", "Living Room", "Bedroom", "Office", "Bathroom", "Hall", "Study"]
    room_types += ["Bedroom", "Playroom", "Utility Room"]
    rooms, placed = [], []
    per_room = objects // len(room_types)
    for r, room_type in enumerate(room_types):
        x0, y0 = (r % 5) * 5.0, (r // 5) * 4.0
        room_id = f"{room_type.lower().replace(' ', '_')}_{r + 1}"
        ids = []
        for n in range(per_room):
            kind = rng.choice(kinds)
            object_id = f"{kind}_{r + 1}_{n + 1}"
            position = {
                "x": round(x0 + rng.uniform(0.3, 4.7), 2),
                "y": round(y0 + rng.uniform(0.3, 3.7), 2),
            }
            placed.append({"id": object_id, "type": kind, "position": position, "properties": []})
            ids.append(object_id)
        polygon = [[x0, y0], [x0 + 5, y0], [x0 + 5, y0 + 4], [x0, y0 + 4]]
        rooms.append({"id": room_id, "type": room_type, "objects": ids, "polygon": polygon})
    return {"start": {"x": 0.5, "y": 0.5}, "rooms": rooms, "objects": placed}


def test_no_error_before_the_user_acts_and_a_failed_connect_clears_the_page(
    browser: Any, server: Server
) -> None:
    page = browser.new_page(viewport=DESKTOP)
    page.goto(server.url + "/")
    page.wait_for_function("document.querySelector('#status').textContent.includes('token')")
    assert page.get_attribute("#status", "class") != "bad"
    assert page.is_hidden("#error") and page.locator("#objects").count() == 0

    page.fill("#token", TOKEN)
    page.click("#token-form button")
    page.wait_for_selector("#objects .object")
    assert page.text_content("#map-version").startswith("map ")
    send(page, "Go to the sofa")

    page.fill("#token", "wrong-token-0123456789")
    page.click("#token-form button")
    page.wait_for_selector("#status.bad")
    assert "refused" in page.text_content("#status")
    assert page.locator("#objects .object").count() == 0 and page.is_hidden("#result")
    page.close()


def test_labels_never_overlap_and_room_names_sit_inside_their_rooms(
    browser: Any, server: Server, home: dict[str, Any], shots: Path
) -> None:
    page = open_page(browser, server)
    assert page.locator("#objects .object").count() == len(home["objects"])
    assert no_overlaps(page) > len(home["objects"])  # names, room names and the start
    assert page.locator("#floor .room-label").count() == len(home["rooms"])
    assert page.evaluate(ROOM_NAMES_INSIDE_JS) == []
    sizes = page.eval_on_selector_all(
        "#floor .label", "nodes => nodes.map(n => parseFloat(getComputedStyle(n).fontSize))"
    )
    assert min(sizes) >= 11
    for _ in range(3):  # zoomed in, the labels are laid out again
        page.click("#zoom-in")
        no_overlaps(page)
    page.screenshot(path=str(shots / "page-zoomed.png"))
    assert page.errors == []
    page.close()


def test_execute_rule_line_route_and_hover_match_the_api(
    browser: Any, server: Server, api: httpx.Client, home: dict[str, Any], shots: Path
) -> None:
    instruction = "go to the sofa, the fridge, the sofa, the fridge"
    expected = api.post("/v1/plan", json={"instruction": instruction}).json()
    sofa, fridge = expected["plan"][:2]
    assert expected["plan"] == [sofa, fridge, sofa, fridge]
    page = open_page(browser, server)
    send(page, instruction)
    assert page.text_content("#decision") == expected["decision"] == "execute"
    assert page.text_content("#rule") == f"Decided by: {expected['explanation']['rule']}"
    assert page.text_content("#rule").endswith(f": {expected['decision']}")
    for score in ("ambiguity", "hallucination", "semantic_conflict", "overall"):
        bar = page.locator(f'#bars .bar[data-score="{score}"]')
        assert float(bar.get_attribute("data-value")) == pytest.approx(expected["risk"][score])
        marks = bar.locator(".mark")
        thresholds = {m["threshold"]: m["value"] for m in expected["explanation"]["marks"][score]}
        assert marks.count() == len(thresholds) >= 1
        for i in range(marks.count()):
            left = marks.nth(i).evaluate(
                "m => { const meter = m.parentNode.getBoundingClientRect();"
                " return (m.getBoundingClientRect().left + 1 - meter.left) / meter.width; }"
            )
            assert left == pytest.approx(
                thresholds[marks.nth(i).get_attribute("data-threshold")], abs=0.01
            )

    # a revisit shows both numbers on one badge; legs are one arrow per step
    drawn = page.locator("#badges .badge")
    badges = {
        drawn.nth(i).get_attribute("data-id"): drawn.nth(i).text_content()
        for i in range(drawn.count())
    }
    assert badges[sofa].startswith("1, 3") and badges[fridge].startswith("2, 4")
    assert page.locator("#route .leg").count() == 4
    assert page.locator("#route .leg[marker-end]").count() == 4
    no_overlaps(page)

    # the plan list and the map follow each other
    page.hover("#route-list li >> nth=1")
    assert "hot" in page.get_attribute(f'#objects .object[data-id="{fridge}"]', "class")
    assert "hot" in page.get_attribute(f'#badges .badge[data-id="{fridge}"]', "class")
    page.hover(f'#objects .object[data-id="{sofa}"] circle', force=True)
    hot_items = page.locator("#route-list li.hot")
    assert hot_items.count() == 2 and sofa in hot_items.first.text_content()
    page.mouse.move(1, 1)
    page.screenshot(path=str(shots / "page-execute.png"), full_page=True)
    assert page.errors == []
    page.close()


def test_clarify_keeps_the_question_and_says_when_an_answer_matches_nothing(
    browser: Any, server: Server, api: httpx.Client, shots: Path
) -> None:
    expected = api.post("/v1/plan", json={"instruction": "Go to the chair"}).json()
    page = open_page(browser, server)
    send(page, "Go to the chair")
    assert page.text_content("#rule") == f"Decided by: {expected['explanation']['rule']}"
    buttons = page.locator("#candidates .choice")
    labels = [
        buttons.nth(i).locator(".choice-label").text_content() for i in range(buttons.count())
    ]
    assert buttons.count() == len(expected["candidates"]) and len(set(labels)) == len(labels)
    assert page.locator("#objects .object.candidate").count() == buttons.count()
    buttons.nth(2).hover()
    chosen = buttons.nth(2).get_attribute("data-id")
    assert "hot" in page.get_attribute(f'#objects .object[data-id="{chosen}"]', "class")
    page.screenshot(path=str(shots / "page-clarify-before.png"), full_page=True)

    page.fill("#reply", "the purple one")
    page.press("#reply", "Enter")
    page.wait_for_selector("#reply-note:not([hidden])")
    assert "matched none" in page.text_content("#reply-note")
    assert page.locator("#candidates .choice").count() == len(labels)

    page.locator("#candidates .choice").nth(2).focus()  # keyboard: focus and Enter
    page.keyboard.press("Enter")
    page.wait_for_selector("#decision.execute")
    assert [page.get_attribute("#badges .badge", "data-id")] == [chosen]
    dialogue = page.text_content("#dialogue")
    assert expected["answer"] in dialogue and "ambiguity 0.83" in dialogue
    assert "the purple one (matched none of them)" in dialogue and f"You: {chosen}" in dialogue
    page.screenshot(path=str(shots / "page-clarify-after.png"), full_page=True)

    send(page, "Go to the lamp")
    page.click("#cancel")
    assert page.is_hidden("#result") and "nothing was executed" in page.text_content("#notice")
    assert page.locator("#objects .object.candidate").count() == 0
    assert page.errors == []
    page.close()


def test_reject_shows_the_conflicting_object_and_the_nearest_existing_name(
    browser: Any, server: Server, api: httpx.Client, home: dict[str, Any], shots: Path
) -> None:
    page = open_page(browser, server)
    fridges = [o["id"] for o in home["objects"] if o["type"] == "refrigerator"]
    send(page, "go to the fridge in the bedroom")
    expected = api.post("/v1/plan", json={"instruction": "go to the fridge in the bedroom"}).json()
    assert page.text_content("#rule") == f"Decided by: {expected['explanation']['rule']}"
    assert page.text_content("#rule").endswith("(δc): reject")
    conflicted = page.locator("#objects .object.conflict")
    assert [
        conflicted.nth(i).get_attribute("data-id") for i in range(conflicted.count())
    ] == fridges
    page.screenshot(path=str(shots / "page-reject-conflict.png"), full_page=True)

    send(page, "Go to the stove")
    page.wait_for_selector("#findings .suggestion")
    assert "there is an oven" in page.text_content("#findings .suggestion")
    ovens = [o["id"] for o in home["objects"] if o["type"] == "oven"]
    suggested = page.locator("#objects .object.suggested")
    assert [suggested.nth(i).get_attribute("data-id") for i in range(suggested.count())] == ovens
    page.screenshot(path=str(shots / "page-reject-missing.png"), full_page=True)
    assert page.errors == []
    page.close()


def test_moving_the_start_changes_what_is_nearest(browser: Any, server: Server) -> None:
    page = open_page(browser, server)
    send(page, "Go to the chair")
    chairs = page.locator("#candidates .choice")
    first, last = chairs.first.get_attribute("data-id"), chairs.last.get_attribute("data-id")
    for chair in (last, first):
        box = page.locator(f'#objects .object[data-id="{chair}"] circle').bounding_box()
        assert box is not None
        page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
        send(page, "Go to the nearest chair")
        page.wait_for_selector("#decision.execute")
        assert page.get_attribute("#badges .badge", "data-id") == chair
    page.fill("#start-input", "oops")
    page.press("#start-input", "Enter")
    assert "two numbers" in page.text_content("#error")
    assert page.errors == []
    page.close()


def test_a_200_object_map_and_a_map_swapped_by_another_client(
    browser: Any, server: Server, api: httpx.Client, home: dict[str, Any], shots: Path
) -> None:
    dense = generated_map(200)
    try:
        assert api.put("/v1/map", json=dense).status_code == 200
        page = open_page(browser, server)
        assert page.locator("#objects .object").count() == 200
        drawn = no_overlaps(page)
        assert page.evaluate(ROOM_NAMES_INSIDE_JS) == []
        hidden_note = page.text_content("#hidden-names")
        shown = page.locator("#floor .object-label").count()
        assert shown + int(hidden_note.split()[0] if hidden_note else 0) == 200
        page.screenshot(path=str(shots / "page-200-objects.png"), full_page=True)
        for _ in range(3):
            page.click("#zoom-in")
            no_overlaps(page)
        page.screenshot(path=str(shots / "page-200-objects-zoomed.png"))
        assert drawn > 0

        # another client puts the bundled map back: the page's next answer is for a map it
        # does not draw, so it reloads the map, drops the result and says so
        page.click("#zoom-fit")
        assert api.put("/v1/map", json=home).status_code == 200
        page.fill("#instruction", "Go to the sofa")
        page.press("#instruction", "Enter")
        page.wait_for_selector("#notice:not([hidden])")
        assert "map in service changed" in page.text_content("#notice")
        assert page.is_hidden("#result")
        assert page.locator("#objects .object").count() == len(home["objects"])
        send(page, "Go to the sofa")  # now it is the map drawn: the answer is shown
        assert page.text_content("#decision") == "execute" and page.is_hidden("#notice")
        assert page.errors == []
        page.close()
    finally:
        api.put("/v1/map", json=home)


def test_phone_width_keyboard_and_contrast(browser: Any, server: Server, shots: Path) -> None:
    page = open_page(browser, server, PHONE)
    assert page.evaluate("document.scrollingElement.scrollWidth") <= PHONE["width"]
    no_overlaps(page)
    before = page.get_attribute("#objects .object circle", "cx")
    page.focus("#floor")
    page.keyboard.press("+")
    assert page.get_attribute("#objects .object circle", "cx") != before
    page.keyboard.press("0")
    send(page, "Go to the sofa, then the fridge")
    no_overlaps(page)
    assert page.evaluate("document.scrollingElement.scrollWidth") <= PHONE["width"]
    ratios = dict(
        page.evaluate(
            CONTRAST_JS,
            [
                "#decision",
                "#rule",
                "#checks",
                "#answer",
                "#legend li span:last-child",
                "#map-version",
                "#floor .object-label",
                "#floor .room-label",
                ".mark-label",
            ],
        )
    )
    assert all(ratio is not None and ratio >= 4.5 for ratio in ratios.values()), ratios
    page.screenshot(path=str(shots / "page-phone.png"), full_page=True)
    assert page.errors == []
    page.close()


def test_map_version_in_responses_is_followed(
    browser: Any, server: Server, api: httpx.Client, home: dict[str, Any]
) -> None:
    """A server that stamps map_version on its answers: the page shows the version, trusts an
    answer stamped with the version it draws, and reloads when the stamp moves on."""
    version = {"now": 7}

    def stamp(route: Any) -> None:
        response = route.fetch()
        body = response.json()
        body["map_version"] = version["now"]
        route.fulfill(response=response, json=body)

    page = open_page(browser, server)
    page.route("**/v1/plan", stamp)
    send(page, "Go to the sofa")
    page.wait_for_function("document.querySelector('#map-version').textContent.includes('v7')")
    assert page.is_hidden("#notice")
    try:
        smaller = dict(home, objects=home["objects"][:-1])
        smaller["rooms"] = [
            dict(room, objects=[i for i in room["objects"] if i != home["objects"][-1]["id"]])
            for room in home["rooms"]
        ]
        assert api.put("/v1/map", json=smaller).status_code == 200
        version["now"] = 8
        page.fill("#instruction", "Go to the sofa")
        page.press("#instruction", "Enter")
        page.wait_for_selector("#notice:not([hidden])")
        assert "(v7 → v8)" in page.text_content("#notice") and page.is_hidden("#result")
        assert page.locator("#objects .object").count() == len(home["objects"]) - 1
        assert "map v8" in page.text_content("#map-version")
    finally:
        api.put("/v1/map", json=home)
    assert page.errors == []
    page.close()
