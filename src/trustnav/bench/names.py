"""One name per planner in every table and figure, in the paper's order."""

from __future__ import annotations

DISPLAY_NAMES = {
    "nsop": "NSOP",
    "rbsgp": "RBSGP",
    "sllmp": "SLLmP",
    "ta-llmpa": "TA-LLmPA",
    "ra-sgf": "RA-SGF",
    "ra-sgf-llm": "RA-SGF (LLM)",
    "hybrid": "RA-SGF (hybrid)",
}
"""The one name of each planner in every table and figure (the paper's names; baselines are
listed first, in the paper's order, and the proposed method last)."""


def display_name(planner: str) -> str:
    return DISPLAY_NAMES.get(planner, planner)


def paper_order(planner: str) -> int:
    """The paper lists its baselines first and the proposed method last; others follow."""
    order = list(DISPLAY_NAMES)
    return order.index(planner) if planner in order else len(order)
