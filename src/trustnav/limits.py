"""Input limits shared by every way in (the command line and the HTTP API), so that an
instruction one of them accepts the other accepts too."""

MAX_INSTRUCTION_CHARS = 1000
"""Longer than any spoken request; the web page's input has the same ``maxlength``."""
MAX_ANSWERS = 8
"""Clarification answers to one instruction."""
MAX_ANSWER_CHARS = 200
