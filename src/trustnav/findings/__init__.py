"""Typed findings: a code and the facts behind it, one renderer for the words."""

from trustnav.findings.flag import Flag, FlagKind
from trustnav.findings.messages import render
from trustnav.findings.model import Code, Finding, Status

__all__ = ["Code", "Finding", "Flag", "FlagKind", "Status", "render"]
