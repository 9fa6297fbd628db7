"""The semantic map: its file format, loading and validation, the index and the paper's tools."""

from trustnav.map.index import MapIndex, ObjectEntry, RoomEntry
from trustnav.map.loader import load_map, parse_map
from trustnav.map.model import SemanticMap

__all__ = ["MapIndex", "ObjectEntry", "RoomEntry", "SemanticMap", "load_map", "parse_map"]
