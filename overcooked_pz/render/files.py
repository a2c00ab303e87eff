"""Frames to files: PNG, looping GIF, and a contact sheet of frames."""

from __future__ import annotations

import math
from collections.abc import Iterable
from pathlib import Path

import numpy as np
from PIL import Image

from overcooked_pz.render.draw import DEFAULT_COLORS, RGB, RenderError


def _as_image(frame: np.ndarray | Image.Image) -> Image.Image:
    if isinstance(frame, Image.Image):
        return frame.convert("RGB")
    array = np.asarray(frame)
    if array.ndim != 3 or array.shape[2] != 3:
        raise RenderError(f"a frame must be an (H, W, 3) array, got shape {array.shape}")
    return Image.fromarray(array.astype(np.uint8), "RGB")


def _prepare(path: str | Path) -> Path:
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RenderError(f"{path}: cannot create the folder: {exc.strerror}") from None
    return path


def _save(image: Image.Image, path: Path, **kwargs: object) -> Path:
    try:
        image.save(path, **kwargs)
    except (OSError, ValueError, KeyError) as exc:
        raise RenderError(f"{path}: cannot write the image: {exc}") from None
    return path


def _frames(frames: Iterable[np.ndarray | Image.Image]) -> list[Image.Image]:
    images = [_as_image(f) for f in frames]
    if not images:
        raise RenderError("no frames to write")
    return images


def _pad(images: list[Image.Image], background: RGB) -> list[Image.Image]:
    """Frames of one size (orders or a caption can change a frame's height)."""
    w = max(i.width for i in images)
    h = max(i.height for i in images)
    out = []
    for image in images:
        if image.size != (w, h):
            canvas = Image.new("RGB", (w, h), background)
            canvas.paste(image, (0, 0))
            image = canvas
        out.append(image)
    return out


def save_png(frame: np.ndarray | Image.Image, path: str | Path) -> Path:
    """Write one frame as a PNG (creating the folder)."""
    return _save(_as_image(frame), _prepare(path), format="PNG")


def save_gif(frames: Iterable[np.ndarray | Image.Image], path: str | Path, fps: float = 6) -> Path:
    """Write frames as a looping GIF at ``fps`` frames a second."""
    if fps <= 0:
        raise RenderError(f"fps: must be positive, got {fps}")
    images = _pad(_frames(frames), DEFAULT_COLORS["bar"])
    duration = max(20, int(round(1000 / fps)))
    return _save(
        images[0], _prepare(path), format="GIF", save_all=True, append_images=images[1:], duration=duration, loop=0
    )


def frame_strip(frames: Iterable[np.ndarray | Image.Image], columns: int = 4, gap: int = 6) -> Image.Image:
    """Frames side by side in rows of ``columns``, on a white sheet."""
    if columns < 1:
        raise RenderError(f"columns: must be at least 1, got {columns}")
    images = _pad(_frames(frames), (255, 255, 255))
    w, h = images[0].size
    cols = min(columns, len(images))
    rows = math.ceil(len(images) / cols)
    sheet = Image.new("RGB", (cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap), (255, 255, 255))
    for k, image in enumerate(images):
        r, c = divmod(k, cols)
        sheet.paste(image, (gap + c * (w + gap), gap + r * (h + gap)))
    return sheet


def save_strip(frames: Iterable[np.ndarray | Image.Image], path: str | Path, columns: int = 4) -> Path:
    """Write frames as one PNG contact sheet, ``columns`` to a row."""
    return _save(frame_strip(frames, columns), _prepare(path), format="PNG")
