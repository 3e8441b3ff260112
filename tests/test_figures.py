"""Figures on hand-made records: the paper's symbols and units, PNG at 200 dpi with an SVG beside, the paper's table."""

from pathlib import Path
from types import SimpleNamespace

import matplotlib.pyplot as plt
import pandas as pd
import pytest
from matplotlib.image import imread

from bioswim.analysis.figure_files import DPI, save
from bioswim.analysis.labels import axis_label, value_label, values_label
from bioswim.analysis.plots import cross_heatmap


@pytest.mark.parametrize(
    ("key", "value", "label"),
    [
        ("amplitude_deg", 20.0, "Φ = 20°"),
        ("frequency_hz", 1.4, "f = 1.4 Hz"),
        ("train_roughness_h", 0.5, "trained on 0.5H"),
        ("tail", "inclined", "tail = inclined"),
        ("double", True, "double = True"),
    ],
)
def test_a_swept_value_reads_with_the_paper_s_symbol_and_unit(key, value, label):
    assert value_label(key, value) == label


def test_groups_and_axes_read_as_a_paper_writes_them():
    assert values_label(["waveform", "amplitude_deg"], ("sine", 30.0)) == "waveform = sine, Φ = 30°"
    assert axis_label("z_d") == "z_d (m)" and axis_label("frequency_hz") == "f (Hz)"
    assert axis_label("in_band_fraction") == "in band fraction"


def test_a_figure_is_a_200_dpi_png_with_an_svg_beside_it(tmp_path):
    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.plot([0, 1], [0, 1], label="Φ = 20°")
    ax.legend()
    save(fig, tmp_path / "line.png")
    assert imread(tmp_path / "line.png").shape[:2] == (2 * DPI, 3 * DPI)
    assert "Φ = 20°" in (tmp_path / "line.svg").read_text()  # text kept as text


def test_the_cross_table_heatmap_shows_the_paper_s_table_beside_ours_and_no_negative_zero(tmp_path):
    rows = [(e, t, d) for e in (0.0, 1.0) for t in (0.0, 1.0) for d in (-0.004, 0.002)]  # means of -0.001
    summary = pd.DataFrame(rows, columns=["eval_roughness_h", "train_roughness_h", "distance_m"])
    summary["status"] = "ok"
    summary["run"] = [f"run{i}" for i in range(len(summary))]
    paper = {0.0: {0.0: 6.75, 1.0: 6.07}, 1.0: {0.0: 5.09, 1.0: 5.77}}
    records = SimpleNamespace(summary=summary, folder=Path(tmp_path))
    cross_heatmap(records, tmp_path / "cross.png", "distance_m", "train_roughness_h", "eval_roughness_h", paper=paper)
    svg = (tmp_path / "cross.svg").read_text()
    assert "paper" in svg and "6.75" in svg and "5.77" in svg
    assert "-0.00" not in svg and "0.00" in svg
    assert "distance (m)" in svg
