"""Figures on hand-made records: the paper's symbols and units, PNG at 200 dpi with an SVG beside, the paper's table."""

from pathlib import Path
from types import SimpleNamespace

import matplotlib.pyplot as plt
import pandas as pd
import pytest
from matplotlib.image import imread

from bioswim.analysis.figure_files import DPI, figure_title, panel_grid, save
from bioswim.analysis.labels import axis_label, value_label, values_label
from bioswim.analysis.plots import cross_heatmap, metric_vs_sweep, path_tracking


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


@pytest.mark.parametrize(
    ("count", "shape"), [(1, (1, 1)), (2, (1, 2)), (3, (1, 3)), (4, (2, 2)), (5, (2, 3)), (7, (3, 3)), (10, (4, 3))]
)
def test_panels_wrap_into_an_even_grid_of_at_most_three_columns(count, shape):
    fig, axes = panel_grid(count, (2.0, 1.5))
    assert len(axes) == len(fig.axes) == count  # the grid's unused cells are gone
    assert {ax.get_subplotspec().get_geometry()[:2] for ax in axes} == {shape}
    assert tuple(fig.get_size_inches()) == (2.0 * shape[1], 1.5 * shape[0])
    plt.close(fig)


def test_a_sweep_over_four_amplitudes_is_a_two_by_two_figure_labelled_on_its_left_column(tmp_path):
    rows = [(a, w, f, f * a / 100) for a in (20, 30, 40, 60) for w in ("square", "sine") for f in (0.5, 1.0, 2.0)]
    summary = pd.DataFrame(rows, columns=["amplitude_deg", "waveform", "frequency_hz", "mean_speed"])
    summary["status"], summary["seed"] = "ok", 0
    summary["run"] = [f"run{i}" for i in range(len(summary))]
    records = SimpleNamespace(summary=summary, folder=Path(tmp_path))
    metric_vs_sweep(records, tmp_path / "sweep.png", "frequency_hz", "mean_speed", "waveform", panel="amplitude_deg")
    assert imread(tmp_path / "sweep.png").shape[:2] == (round(2 * 3.6 * DPI), round(2 * 4.2 * DPI))
    svg = (tmp_path / "sweep.svg").read_text()
    assert svg.count("mean speed") == 2 and "Φ = 60°" in svg  # the y label once per row


def test_a_groups_band_is_found_whether_its_key_is_spaced_or_not():
    """The study files key bands `gait=alternate`; panels are labelled `gait = alternate` (the band went undrawn)."""
    from bioswim.analysis.plots_learning import of_group

    bands = {"gait=synchronous": 6.0, "gait=alternate": 1.0}
    assert of_group(bands, "gait = alternate") == 1.0 and of_group(bands, "gait=synchronous") == 6.0
    assert of_group(bands, "gait = other") is None and of_group(None, "gait = alternate") is None


def test_a_figure_title_is_drawn_above_the_panels_and_wraps_inside_a_narrow_figure(tmp_path):
    title = "Fish: speed against command frequency per waveform and amplitude (Fig. 5)"
    fig, ax = plt.subplots(figsize=(4.2, 3.6))
    ax.plot([0, 1], [0, 1])
    with figure_title(title):
        save(fig, tmp_path / "f.png")
    lines = fig.get_suptitle().splitlines()
    assert len(lines) == 2 and " ".join(lines) == title  # 4.2 in holds about 50 characters a line
    assert fig.texts[0].get_window_extent().y0 > ax.get_window_extent().y1  # above the panel, not over it
    fig, _ = plt.subplots()
    save(fig, tmp_path / "untitled.png")
    assert fig.get_suptitle() == ""  # outside a study's figure loop, a figure keeps the title it was given


def test_a_path_figure_draws_the_shared_desired_path_once(tmp_path):
    runs = pd.DataFrame({"run": ["a", "b"], "seed": [0, 1], "status": ["ok", "ok"]})
    tables = {
        "points": pd.DataFrame({"point": ["A"], "x_m": [1.0], "y_m": [0.5]}),
        "path": pd.DataFrame({"x_m": [0.0, 1.0, 2.0], "y_m": [0.0, 0.5, 0.5]}),
        "metrics": pd.DataFrame({"x": [0.0, 1.0], "y": [0.0, 0.4]}),
    }
    records = SimpleNamespace(summary=runs, table=lambda run, name="metrics": tables[name])
    path_tracking(records, tmp_path / "path.png")
    svg = (tmp_path / "path.svg").read_text()
    assert svg.count(">desired<") == 1 and svg.count(">actual (seed ") == 2
