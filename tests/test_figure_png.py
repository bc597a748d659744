"""planner.output.figures.png_bytes: a figure laid out by tight_layout is saved as it is
(one layout pass: no bbox_inches="tight"), one with ink outside it is cropped to its ink,
so nothing is clipped."""
import struct

from planner.output.figures import PNG_DPI, png_bytes, pyplot


def _png_size(png: bytes) -> tuple:
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", png[16:24])          # IHDR: width, height


def _figure(title: str):
    fig, ax = pyplot().subplots(figsize=(4, 3))
    ax.plot([0, 1], [0, 1])
    ax.set_title(title)
    fig.tight_layout()
    return fig


def test_a_figure_that_fits_is_saved_at_its_own_size():
    assert _png_size(png_bytes(_figure("short"))) == (4 * PNG_DPI, 3 * PNG_DPI)


def test_a_title_wider_than_the_figure_is_not_clipped():
    width, _ = _png_size(png_bytes(_figure("a title far wider than this small figure " * 3)))
    assert width > 4 * PNG_DPI                          # cropped to the ink: the title whole


def test_a_3d_figure_is_cropped_to_its_ink():
    fig = pyplot().figure(figsize=(4, 4))
    fig.add_subplot(projection="3d").plot([0, 1], [0, 1], [0, 1])
    assert _png_size(png_bytes(fig)) != (4 * PNG_DPI, 4 * PNG_DPI)
