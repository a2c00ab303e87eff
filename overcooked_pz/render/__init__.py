"""Pictures of a kitchen state: a compact text grid and a top-down RGB frame, without a display.

Both are pure functions of ``(layout, state)``. The RGB frame puts the grid at the image origin
(cell ``(x, y)`` covers :func:`cell_box`) with a status bar below it, so other modules can draw
their own marks with the small helpers here (:func:`draw_cross`, :func:`draw_arrow`,
:func:`draw_label`, :func:`draw_goal`, :func:`draw_path`) or pass :class:`Annotations`.

Modules: :mod:`.draw` (colours, primitives), :mod:`.tiles` (each tile and object, from the
layout's tile table), :mod:`.frame` (the frame and its status bar), :mod:`.files` (PNG, GIF,
contact sheets) and :mod:`.ansi` (the text grid).
"""

from overcooked_pz.render.ansi import (
    FACING_ARROWS,
    FACING_NAMES,
    INGREDIENT_LETTERS,
    held_text,
    object_letter,
    pot_text,
    render_ansi,
)
from overcooked_pz.render.draw import (
    AGENT_COLORS,
    DEFAULT_COLORS,
    RGB,
    Box,
    Font,
    RenderError,
    agent_color,
    cell_box,
    cell_center,
    circle_box,
    draw_arrow,
    draw_check,
    draw_cross,
    draw_goal,
    draw_label,
    draw_path,
    get_font,
    inset,
    text_size,
)
from overcooked_pz.render.files import frame_strip, save_gif, save_png, save_strip
from overcooked_pz.render.frame import Annotations, render_image, render_rgb
from overcooked_pz.render.tiles import draw_dish, draw_ingredient, draw_object

__all__ = [
    "AGENT_COLORS",
    "DEFAULT_COLORS",
    "FACING_ARROWS",
    "FACING_NAMES",
    "INGREDIENT_LETTERS",
    "RGB",
    "Annotations",
    "Box",
    "Font",
    "RenderError",
    "agent_color",
    "cell_box",
    "cell_center",
    "circle_box",
    "draw_arrow",
    "draw_check",
    "draw_cross",
    "draw_dish",
    "draw_goal",
    "draw_ingredient",
    "draw_label",
    "draw_object",
    "draw_path",
    "frame_strip",
    "get_font",
    "held_text",
    "inset",
    "object_letter",
    "pot_text",
    "render_ansi",
    "render_image",
    "render_rgb",
    "save_gif",
    "save_png",
    "save_strip",
    "text_size",
]
