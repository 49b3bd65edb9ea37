"""Figures: the front marks the picks, the timeline draws the given plans on UTC date axes with
non-overlapping labels, a legend of exactly the drawn kinds and visible short burns."""
from datetime import datetime, timezone

import matplotlib.dates as mdates
import pytest

from deploy_planner import plots
from deploy_planner.astro.epochs import iso_to_jd, jd_to_iso
from deploy_planner.model import Leg, Orbit, Plan, Release
from deploy_planner.schedule import timeline

START = "2025-01-01T00:00:00Z"


def make_plan(parts, propellant=1.0, feasible=True, disposal=None):
    """A plan releasing one satellite per entry of ``parts`` [(satellite id, {part: days})]."""
    jd, releases = iso_to_jd(START), []
    for sid, durations in parts:
        leg = Leg("low_thrust_j2_drift", 0.1, dict(durations), [0.1, 0.1], {"prop_1": 0.05, "prop_2": 0.05})
        jd += leg.duration
        releases.append(Release(sid, leg, jd_to_iso(jd), Orbit(a=1.1), 90.0))
    return Plan(order=[s for s, _ in parts], releases=releases, propellant=propellant,
                duration=jd - iso_to_jd(START), feasible=feasible, disposal=disposal)


def two_leg(sid, wait):
    return sid, {"transfer_1": 1.0, "drift_wait": wait, "transfer_2": 1.0}


def artists(fig, prefix):
    """Artists of ``fig`` whose gid starts with ``prefix``."""
    return [a for a in fig.findobj() if isinstance(a.get_gid(), str) and a.get_gid().startswith(prefix)]


def legend_texts(fig):
    return [t.get_text() for lg in fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
            for t in lg.get_texts()]


def test_front_marks_cheapest_fastest_knee_and_the_scheduled_plan():
    plans = [make_plan([two_leg("a", w)], propellant=p) for w, p in ((98.0, 10.0), (18.0, 11.0), (8.0, 20.0))]
    plans.append(make_plan([two_leg("a", 50.0)], propellant=30.0, feasible=False))
    picks = {"cheapest": 0, "fastest": 2, "knee": 1}
    fig = plots.front_figure(plans, picks, 2, "m, run r: front")
    for name, k in (*picks.items(), ("selected", 2)):
        (line,) = artists(fig, f"pick:{name}")
        assert list(line.get_xdata()) == [plans[k].duration] and list(line.get_ydata()) == [plans[k].propellant]
    texts = legend_texts(fig)
    assert [t.split(":")[0] for t in texts] == ["feasible (3)", "infeasible (1)", "cheapest feasible",
                                                "fastest feasible", "knee feasible", "scheduled"]
    assert texts[2] == "cheapest feasible: #0, 10.00 kg, 100.00 d"
    assert texts[-1] == "scheduled: #2 (fastest)"
    assert fig.get_suptitle() == "m, run r: front"


def test_timeline_draws_the_plans_of_its_rows_on_utc_date_axes():
    a = make_plan([two_leg("a", 30.0), two_leg("b", 60.0)])
    b = make_plan([two_leg("b", 300.0), two_leg("a", 400.0), two_leg("c", 5.0)])
    fig = plots.timeline_figure([("first", timeline(a, START)), ("second", timeline(b, START))], "the title")
    fig.canvas.draw()
    for r, p in enumerate((a, b)):
        xs = sorted(line.get_xdata()[0] for line in artists(fig, f"release:{r}"))
        want = [mdates.date2num(datetime.fromisoformat(rel.epoch.replace("Z", "+00:00"))) for rel in p.releases]
        assert xs == pytest.approx(want, abs=1e-6)
        labels = [t.get_text() for t in artists(fig, f"release-label:{r}")]
        assert sorted(labels) == sorted(rel.satellite_id for rel in p.releases)
        ax = fig.axes[r]
        assert ax.get_title(loc="left").startswith(("first", "second")[r])
        ticks = [t.get_text() for t in ax.get_xticklabels() if t.get_text()]
        assert len(ticks) >= 3
        days = [datetime.strptime(t, "%Y-%m-%d").replace(tzinfo=timezone.utc) for t in ticks]
        lo, hi = (mdates.num2date(x) for x in ax.get_xlim())
        assert all(lo <= d <= hi for d in days)
        assert lo < datetime(2025, 1, 1, tzinfo=timezone.utc) < hi
    assert fig.axes[1].get_xlabel() == "date (UTC)"
    assert fig.get_suptitle() == "the title"


def test_timeline_legend_lists_exactly_the_drawn_kinds():
    plain = make_plan([two_leg("a", 30.0)])
    disposal = Leg("disposal", 1.0, {"transfer_1": 2.0})
    full = make_plan([("a", {"coast": 1.0, "transfer_1": 1.0, "drift_wait": 20.0, "transfer_2": 1.0,
                             "phasing": 3.0})], disposal=disposal)
    for p, kinds in ((plain, ["burn", "drift_wait", "release"]), (full, list(plots.KINDS))):
        fig = plots.timeline_figure([("p", timeline(p, START))], "t")
        drawn = {a.get_gid().split(":")[0] for a in artists(fig, "") if ":" in a.get_gid()}
        drawn.discard("release-label")
        assert drawn == set(kinds)
        assert [t.split(" (")[0] for t in legend_texts(fig)] == [plots.LABELS[k] for k in kinds]


def test_release_labels_do_not_overlap():
    """Six releases within two hours of each other on a 1000-day axis: labels in tiers, no overlap."""
    parts = [two_leg("first", 990.0)] + [(f"sat-{k}", {"phasing": 0.02}) for k in range(6)]
    fig = plots.timeline_figure([("p", timeline(make_plan(parts), START))], "t")
    fig.canvas.draw()
    boxes = [t.get_window_extent() for t in artists(fig, "release-label:0")]
    assert len(boxes) == 7
    assert len({round(b.y0) for b in boxes}) >= 6  # stacked
    for i, b in enumerate(boxes):
        for c in boxes[i + 1:]:
            assert not b.overlaps(c), (b, c)
    axes_box = fig.axes[0].get_window_extent()
    assert all(axes_box.y0 <= b.y0 and b.y1 <= axes_box.y1 for b in boxes)  # inside its panel


def test_short_events_are_drawn_at_the_minimum_width_next_to_each_other():
    """A first burn keeps its start; a last burn and the phasing after it are drawn side by side,
    ending at the release; a phasing between two releases is centred; long events keep their width."""
    p = make_plan([("a", {"transfer_1": 0.05, "drift_wait": 900.0, "transfer_2": 0.05, "phasing": 0.1}),
                   ("b", {"phasing": 0.5}), ("c", {"drift_wait": 99.3})])
    fig = plots.timeline_figure([("p", timeline(p, START))], "t")
    w = plots.MIN_WIDTH_FRACTION * p.duration
    t0 = mdates.date2num(datetime(2025, 1, 1, tzinfo=timezone.utc))
    rel_a = t0 + 900.2
    first, last = sorted(artists(fig, "burn:0"), key=lambda r: r.get_x())
    ph_a, ph_b = sorted(artists(fig, "phasing:0"), key=lambda r: r.get_x())
    assert all(b.get_width() == pytest.approx(w) for b in (first, last, ph_a, ph_b))
    assert first.get_x() == pytest.approx(t0, abs=1e-6)
    assert last.get_x() == pytest.approx(rel_a - 2 * w, abs=1e-6)
    assert ph_a.get_x() == pytest.approx(rel_a - w, abs=1e-6)
    assert ph_b.get_x() + w / 2 == pytest.approx(rel_a + 0.25, abs=1e-6)
    assert sorted(b.get_width() for b in artists(fig, "drift_wait:0")) == pytest.approx([99.3, 900.0])
    assert first.get_zorder() > ph_a.get_zorder() > artists(fig, "drift_wait:0")[0].get_zorder()
    assert "events shorter than 4.0 d drawn 4.0 d wide" in fig.axes[0].get_title(loc="left")
    # no widening needed: no note, true widths
    q = make_plan([("a", {"transfer_1": 10.0, "drift_wait": 90.0})])
    fig = plots.timeline_figure([("q", timeline(q, START))], "t")
    assert "drawn" not in fig.axes[0].get_title(loc="left")
    assert [b.get_width() for b in artists(fig, "burn:0")] == pytest.approx([10.0])


def test_save_writes_a_png_titled_like_the_figure(tmp_path):
    from PIL import Image

    fig = plots.timeline_figure([("p", timeline(make_plan([two_leg("a", 3.0)]), START))], "m, run r: x")
    path = plots.save(fig, tmp_path / "t.png")
    with Image.open(path) as im:
        assert im.text["Title"] == "m, run r: x" and im.size[0] == int(plots._WIDTH * 110)


def test_short_timelines_tick_date_and_time():
    p = make_plan([("a", {"transfer_1": 0.2, "phasing": 1.3})])
    fig = plots.timeline_figure([("p", timeline(p, START))], "t")
    fig.canvas.draw()
    ticks = [t.get_text() for t in fig.axes[0].get_xticklabels() if t.get_text()]
    assert len(ticks) >= 3
    assert all(datetime.strptime(t, "%Y-%m-%d\n%H:%M").year == 2025 for t in ticks)
