"""Typed errors whose message tells the user what to fix.

Every error a user can cause (a wrong path, an invalid map, a bad dataset, an unknown planner)
is a subclass of :class:`TrustnavError`; the CLI prints its message on one line and exits 2.
"""


class TrustnavError(Exception):
    """Base class of every user-facing error."""


class MapError(TrustnavError):
    """The semantic map file is missing, not JSON, or not a valid map."""


class DatasetError(TrustnavError):
    """The benchmark dataset file is missing, not JSON, or inconsistent with the map."""


class ConfigError(TrustnavError):
    """The configuration (TOML file, option or environment variable) is invalid."""


class UnknownPlannerError(TrustnavError):
    """A planner name that is not registered."""
