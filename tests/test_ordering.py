"""Ordering cues: the order of the plan, on the bundled home (start 0.2, 4.0)."""

from __future__ import annotations

import pytest

from trustnav import build_navigator, open_map

HOME = build_navigator("ra-sgf", open_map())


@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        # as named
        ("Go to the bathtub and the sofa", ["bathtub_bt_1", "sofa_lr_1"]),
        ("Go to the bathtub, the tv and the sofa", ["bathtub_bt_1", "tv_lr_1", "sofa_lr_1"]),
        ("Visit the sofa and then inspect the refrigerator.", ["sofa_lr_1", "refrigerator_k_1"]),
        (
            "go to the printer. then the toilet. finally the sofa",
            ["printer_of_1", "toilet_bt_1", "sofa_lr_1"],
        ),
        ("Go to the oven next the tv", ["oven_k_1", "tv_lr_1"]),
        # moved by cues
        ("Go to the fridge, but first check the oven", ["oven_k_1", "refrigerator_k_1"]),
        ("Go to the bathtub after the toilet", ["toilet_bt_1", "bathtub_bt_1"]),
        ("Go to the fridge after checking the oven", ["oven_k_1", "refrigerator_k_1"]),
        ("Before going to the bed in bedroom 1, check the TV", ["tv_lr_1", "bed_b1_1"]),
        ("After you check the sink in the bathroom, go to the sofa", ["sink_bt_1", "sofa_lr_1"]),
        ("Once you have seen the printer, go to the sofa", ["printer_of_1", "sofa_lr_1"]),
        ("Go to the toilet before the dresser", ["toilet_bt_1", "dresser_b1_1"]),
        (
            "Visit the TV, then the fridge, but before that the sofa",
            ["tv_lr_1", "sofa_lr_1", "refrigerator_k_1"],
        ),
        (
            "Visit the microwave before the oven, but only after the trash can.",
            ["trash_can_k_1", "microwave_k_1", "oven_k_1"],
        ),
        (
            "Check the smoke detector, then the bathtub, and finish at the toilet",
            ["smoke_detector_co_1", "bathtub_bt_1", "toilet_bt_1"],
        ),
        ("Start with the printer, then go to the sofa", ["printer_of_1", "sofa_lr_1"]),
        # sets with no order: nearest-first from where the robot is
        (
            "Go to the toilet, the bathtub and the washing machine in any order",
            ["bathtub_bt_1", "washing_machine_bt_1", "toilet_bt_1"],
        ),
        (
            "Visit the bathtub and the printer, whichever is closer first",
            ["printer_of_1", "bathtub_bt_1"],
        ),
        (
            "Make sure the bathtub and the printer are checked first, then go to the sofa",
            ["printer_of_1", "bathtub_bt_1", "sofa_lr_1"],
        ),
        (
            "Go to the sofa, but make sure the bathtub and the printer are checked first",
            ["printer_of_1", "bathtub_bt_1", "sofa_lr_1"],
        ),
        ("Check all the windows in bedroom 2", ["window_b2_2", "window_b2_1"]),
        ("Visit the tv and the sofa in this order", ["tv_lr_1", "sofa_lr_1"]),
        ("Go to the bathtub last, first the sofa", ["sofa_lr_1", "bathtub_bt_1"]),
        # operator shorthand
        ("sofa -> fridge -> bed in bedroom 2", ["sofa_lr_1", "refrigerator_k_1", "bed_b2_1"]),
        ("sofa > tv > toilet", ["sofa_lr_1", "tv_lr_1", "toilet_bt_1"]),
        ("1. sofa 2. fridge 3. toilet", ["sofa_lr_1", "refrigerator_k_1", "toilet_bt_1"]),
        ("sofa_lr_1 then fridge", ["sofa_lr_1", "refrigerator_k_1"]),
        ("bed (bedroom 2)", ["bed_b2_1"]),
        ("1) bathtub 2) microwave 3) sofa", ["bathtub_bt_1", "microwave_k_1", "sofa_lr_1"]),
        ("sofa but first toilet", ["toilet_bt_1", "sofa_lr_1"]),
        (
            "check the oven, the sofa and the printer, and do the printer first",
            ["printer_of_1", "oven_k_1", "sofa_lr_1"],
        ),
        ("go to the bathtub, then whichever chair is closer", ["bathtub_bt_1", "chair_k_2"]),
        (
            "Go to the printer. But before that, check the bathtub.",
            ["bathtub_bt_1", "printer_of_1"],
        ),
        ("Go to the dresser. But first, the oven.", ["oven_k_1", "dresser_b1_1"]),
        ("go to the sofa; before that the bathtub", ["bathtub_bt_1", "sofa_lr_1"]),
        ("Check the printer. Before doing that, check the sofa.", ["sofa_lr_1", "printer_of_1"]),
        (
            "Prior to visiting the bathtub, please inspect the washing machine.",
            ["washing_machine_bt_1", "bathtub_bt_1"],
        ),
        (
            "Navigate to the microwave, but prior to that, visit the oven.",
            ["oven_k_1", "microwave_k_1"],
        ),
        (
            "Navigate to the coffee machine; however, before that, go to the sink in the kitchen.",
            ["sink_k_1", "coffee_machine_k_1"],
        ),
        # a target named again is an anchor, not a second visit
        (
            "Visit the printer, the tv and the bathtub, but the printer last",
            ["tv_lr_1", "bathtub_bt_1", "printer_of_1"],
        ),
        (
            "Before the bathtub, go to the toilet, and after the bathtub go to the washing machine",
            ["toilet_bt_1", "bathtub_bt_1", "washing_machine_bt_1"],
        ),
        ("Go to the oven, and after the oven the sofa", ["oven_k_1", "sofa_lr_1"]),
        (
            "go to the fridge last then the sofa then the bathtub",
            ["sofa_lr_1", "bathtub_bt_1", "refrigerator_k_1"],
        ),
        (
            "go to the bathtub last and the tv first then the sofa",
            ["tv_lr_1", "sofa_lr_1", "bathtub_bt_1"],
        ),
    ],
)
def test_plan_order(instruction: str, plan: list[str]) -> None:
    result = HOME.handle(instruction)
    assert (result.decision, result.plan) == ("execute", plan), result.risk.flags
