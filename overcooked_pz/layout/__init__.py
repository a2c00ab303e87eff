"""Kitchen layouts: a frozen, validated :class:`Layout` (:mod:`.model`), read from Overcooked-AI
``.layout`` files or from our YAML format, and the registry of shipped layouts (:mod:`.files`)."""

from overcooked_pz.layout.files import (
    CLASSIC_LAYOUTS,
    LAYOUT_DIR,
    YAML_FIELDS,
    layout_from_overcooked_ai_dict,
    layout_from_yaml_dict,
    layout_names,
    load_layout,
    read_layout_file,
    read_overcooked_ai_dict,
    shipped_layout_paths,
    unknown_layout_message,
)
from overcooked_pz.layout.model import Layout, LayoutError, adjacent_floor, describe_terrain, flood, parse_grid

__all__ = [
    "CLASSIC_LAYOUTS",
    "LAYOUT_DIR",
    "YAML_FIELDS",
    "Layout",
    "LayoutError",
    "adjacent_floor",
    "describe_terrain",
    "flood",
    "layout_from_overcooked_ai_dict",
    "layout_from_yaml_dict",
    "layout_names",
    "load_layout",
    "parse_grid",
    "read_layout_file",
    "read_overcooked_ai_dict",
    "shipped_layout_paths",
    "unknown_layout_message",
]
