"""Figures (matplotlib, Agg backend: no display needed).

* :func:`plot_strategy_fronts`: propellant against duration of single-transfer strategy fronts.
* :func:`front_figure`: a plan front (propellant [kg] against mission duration [d]) with the
  cheapest, fastest, knee and scheduled plans marked.
* :func:`timeline_figure`: the dated events of one or more plans (the scheduled plan first), one
  panel per plan, each on its own UTC date axis.

The figure builders return a :class:`matplotlib.figure.Figure` (tests read its artists);
:func:`save` writes it as a PNG and closes it. Artists that stand for plan content carry a
``gid``: ``"<kind>:<row>"`` for timeline events (kind one of :data:`KINDS`, row the index into
the ``rows`` argument), ``"release-label:<row>"`` for satellite labels and ``"pick:<name>"``
for the front's markers.
"""
from datetime import datetime, timedelta, timezone

import matplotlib

matplotlib.use("Agg")
import matplotlib.dates as mdates  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

#: timeline event kinds in legend order, their colours and legend labels
KINDS = ("coast", "burn", "drift_wait", "phasing", "release", "disposal")
COLOURS = {"coast": "0.82", "burn": "tab:red", "drift_wait": "tab:blue", "phasing": "tab:orange",
           "release": "k", "disposal": "tab:purple"}
LABELS = {"coast": "coast", "burn": "burn", "drift_wait": "drift wait", "phasing": "phasing",
          "release": "release", "disposal": "disposal"}
#: an event bar is drawn at least this fraction of its panel's time span wide, so that a thrust
#: arc or a phasing of hours stays visible beside drift waits of months (see ``_drawn_bars``)
MIN_WIDTH_FRACTION = 0.004
_ZORDER = {"burn": 3.5, "phasing": 3.0, "disposal": 3.0}
#: front markers: name -> (marker, colour, size)
PICK_STYLE = {"cheapest": ("s", "tab:green", 9), "fastest": ("D", "tab:purple", 8),
              "knee": ("^", "tab:orange", 10)}

_UNIX_EPOCH = datetime(1970, 1, 1, tzinfo=timezone.utc)
_JD_UNIX_EPOCH = 2440587.5
# timeline layout [in]: the axis is laid out in inches so that label tiers get fixed room
_WIDTH, _LEFT, _RIGHT, _TOP, _BOTTOM = 11.0, 0.35, 0.35, 0.62, 0.2
_BAR, _TIER, _PANEL_HEAD, _PANEL_FOOT = 0.26, 0.16, 0.26, 0.42


def plot_strategy_fronts(fronts, path, title=""):
    """Propellant [kg] against duration [d] for each strategy front; writes a PNG."""
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    for fr in fronts:
        if fr.legs.n == 0:
            continue
        order = np.argsort(fr.duration_days)
        ax.plot(fr.duration_days[order], fr.propellant[order], "o-", ms=3, lw=1, label=fr.strategy)
    ax.set_xscale("log")
    ax.set_xlabel("transfer duration [d] (log scale)")
    ax.set_ylabel("propellant [kg]")
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def save(fig, path, dpi=110):
    """Write ``fig`` as a PNG (its suptitle as the PNG's Title) and close it; returns ``path``."""
    title = fig.get_suptitle()
    fig.savefig(path, dpi=dpi, metadata={"Title": title})
    plt.close(fig)
    return path


def utc_datetime(jd: float) -> datetime:
    """UTC :class:`datetime` of a Julian date (the uniform UTC of :mod:`deploy_planner.astro.epochs`)."""
    return _UNIX_EPOCH + timedelta(days=float(jd) - _JD_UNIX_EPOCH)


def _num(jd: float) -> float:
    """Matplotlib date number (days) of a Julian date."""
    return float(mdates.date2num(utc_datetime(jd)))


def front_figure(plans, picks: dict, selected: int, title: str):
    """Propellant [kg] against duration [d] of every plan of a front.

    ``picks`` maps "cheapest", "fastest", "knee" to plan indices (the scheduler's choices);
    ``selected`` is the index of the scheduled plan, ringed. Feasible plans are dots,
    infeasible ones crosses; the legend lists exactly what is drawn.
    """
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    for feas, mk, lab in ((True, "o", "feasible"), (False, "x", "infeasible")):
        pts = [(p.duration, p.propellant) for p in plans if p.feasible == feas]
        if pts:
            ax.plot(*zip(*pts), mk, color="tab:blue" if feas else "0.5", ms=4, label=f"{lab} ({len(pts)})",
                    gid=f"plans:{lab}")
    mixed = " feasible" if len({p.feasible for p in plans}) == 2 else ""  # the picks are among those
    for name, (mk, col, ms) in PICK_STYLE.items():
        k = picks[name]
        p = plans[k]
        ax.plot([p.duration], [p.propellant], mk, ms=ms, mfc=col, mec="k", mew=0.6, ls="none", zorder=3,
                label=f"{name}{mixed}: #{k}, {p.propellant:.2f} kg, {p.duration:.2f} d", gid=f"pick:{name}")
    p = plans[selected]
    also = [n for n in PICK_STYLE if picks[n] == selected]
    ax.plot([p.duration], [p.propellant], "o", ms=17, mfc="none", mec="k", mew=1.6, ls="none", zorder=4,
            label=f"scheduled: #{selected}" + (f" ({', '.join(also)})" if also else
                                               f", {p.propellant:.2f} kg, {p.duration:.2f} d"),
            gid="pick:selected")
    ax.set_xlabel("mission duration [d]")
    ax.set_ylabel("propellant [kg]")
    fig.suptitle(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best", framealpha=0.9)
    fig.tight_layout()
    return fig


def _date_format(span_days: float) -> str:
    """Tick label format for an axis spanning ``span_days``."""
    return "%Y-%m-%d" if span_days > 3.0 else "%Y-%m-%d\n%H:%M"


def _label_tiers(releases, x0, px_per_day, fig, renderer, fontsize):
    """Greedy tiers for release labels: each label (sorted by epoch) goes to the lowest tier where
    it clears, by 4 px, the last label placed there. ``releases`` is [(jd, text)];
    returns [(jd, text, tier)]."""
    ends, out = [], []
    for jd, text in sorted(releases, key=lambda t: t[0]):
        t = fig.text(0, 0, text, fontsize=fontsize)
        w = t.get_window_extent(renderer).width
        t.remove()
        cx = (_num(jd) - x0) * px_per_day
        lo, hi = cx - w / 2 - 2, cx + w / 2 + 2
        k = next((k for k, end in enumerate(ends) if lo > end), len(ends))
        if k == len(ends):
            ends.append(hi)
        else:
            ends[k] = hi
        out.append((jd, text, k))
    return out


def _drawn_bars(events, min_w):
    """Bars ``(kind, start jd, drawn width d)`` of the non-release events ``[(event, start jd, end jd)]``
    (in time order), each at least ``min_w`` wide.

    A run of consecutive short events (none longer than ``min_w``, not broken by a release) is
    drawn as adjacent bars of ``min_w`` each, in their order, so that a burn and the phasing
    after it both show. The run keeps its start when it starts the panel or follows a release
    (a first burn), its end when it precedes a release or ends the panel (the last burn and the
    phasing before a release), and is centred otherwise; the widening eats into the long
    events next to it, which are drawn below it.
    """
    out, run = [], []

    def flush(before_release_or_end):
        if not run:
            return
        idx, gs, ge = run[0][0], run[0][2], run[-1][3]
        after_boundary = idx == 0 or events[idx - 1][0].kind == "release"
        width = min_w * len(run)
        if after_boundary and not before_release_or_end:
            x = gs
        elif before_release_or_end and not after_boundary:
            x = ge - width
        else:
            x = 0.5 * (gs + ge) - 0.5 * width
        out.extend((kind, x + j * min_w, min_w) for j, (_, kind, _, _) in enumerate(run))
        run.clear()

    for k, (e, s, t) in enumerate(events):
        if e.kind == "release":
            flush(True)
        elif t - s < min_w:
            run.append((k, e.kind, s, t))
        else:
            flush(False)
            out.append((e.kind, s, t - s))
    flush(True)
    return out


def timeline_figure(rows, title: str, min_width_fraction: float = MIN_WIDTH_FRACTION):
    """One panel per plan, each on its own UTC date axis (the plans of a front span from months to
    decades): its events as bars, releases as black ticks labelled with the satellite id (labels
    stacked in tiers, with a dotted leader, where they would overlap).

    ``rows`` is a list of ``(label, Timeline)``, drawn top to bottom. In each panel, events shorter
    than ``min_width_fraction`` of its time span are drawn that wide (``_drawn_bars``); the
    panel title says so when it happens. The legend lists exactly the event kinds drawn.
    """
    from .astro.epochs import iso_to_jd

    fontsize = 7
    fig = plt.figure(figsize=(_WIDTH, 3.0))
    renderer = fig.canvas.get_renderer()
    ax_w = _WIDTH - _LEFT - _RIGHT
    drawn, widened, panels = set(), [], []
    for r, (label, tl) in enumerate(rows):
        ev = [(e, iso_to_jd(e.start), iso_to_jd(e.end)) for e in tl.events]
        if not ev:
            raise ValueError(f"rows[{r}]: the timeline of {label!r} has no events")
        jd0 = min(s for _, s, _ in ev)
        jd1 = max([jd0 + 1e-3] + [t for *_, t in ev])
        span = jd1 - jd0
        x0, x1 = _num(jd0 - 0.015 * span), _num(jd1 + 0.015 * span)
        ax = fig.add_axes([0, 0, 1, 1])  # placed once the label tiers are known
        ax.xaxis_date(timezone.utc)
        ax.set_xlim(x0, x1)
        min_w = min_width_fraction * span
        widened.append(None)
        releases = [(s, str(e.satellite_id)) for e, s, _ in ev if e.kind == "release"]
        drawn.update(e.kind for e, _, _ in ev)
        bars = _drawn_bars(ev, min_w)
        for kind, s, w in bars:
            ax.barh(0.0, w, left=_num(s), height=_BAR, color=COLOURS.get(kind, "k"), linewidth=0,
                    zorder=_ZORDER.get(kind, 2.0), gid=f"{kind}:{r}")
        if any(w == min_w for *_, w in bars):
            widened[-1] = f"events shorter than {_duration_text(min_w)} drawn {_duration_text(min_w)} wide"
        tiers = _label_tiers(releases, x0, ax_w * fig.dpi / (x1 - x0), fig, renderer, fontsize)
        n_tiers = 1 + max([k for *_, k in tiers] + [-1])
        panels.append((ax, label, tiers, span, _PANEL_HEAD + _TIER * n_tiers + _BAR + _PANEL_FOOT))
    total = sum(h for *_, h in panels)
    H = total + _TOP + _BOTTOM
    fig.set_size_inches(_WIDTH, H)
    top = H - _TOP
    for r, (ax, label, tiers, span, h) in enumerate(panels):
        ax_h = h - _PANEL_HEAD - _PANEL_FOOT
        bottom = top - _PANEL_HEAD - ax_h
        ax.set_position([_LEFT / _WIDTH, bottom / H, ax_w / _WIDTH, ax_h / H])
        top -= h
        ax.set_ylim(0.0, ax_h)  # data units = inches; the bar at the bottom, label tiers above
        yb = _BAR / 2 + 0.02
        for patch in ax.patches:
            patch.set_y(yb - _BAR / 2)
        for jd, text, k in tiers:
            x = _num(jd)
            ax.plot([x, x], [yb - _BAR / 2 - 0.02, yb + _BAR / 2 + 0.02], "-", color=COLOURS["release"], lw=1.2,
                    zorder=4, gid=f"release:{r}")
            ty = yb + _BAR / 2 + 0.03 + _TIER * k
            if k:
                ax.plot([x, x], [yb + _BAR / 2 + 0.02, ty], ":", color="0.4", lw=0.6, zorder=1)
            ax.text(x, ty, text, fontsize=fontsize, ha="center", va="bottom", zorder=5, gid=f"release-label:{r}",
                    bbox={"boxstyle": "square,pad=0.05", "fc": "white", "ec": "none", "alpha": 0.8})
        ax.set_yticks([])
        ax.set_title(label + (f"; {widened[r]}" if widened[r] else ""), fontsize=8, loc="left", pad=3)
        ax.xaxis.set_major_locator(mdates.AutoDateLocator(minticks=4, maxticks=9, tz=timezone.utc))
        ax.xaxis.set_major_formatter(mdates.DateFormatter(_date_format(span), tz=timezone.utc))
        ax.tick_params(axis="x", labelsize=7, pad=2)
        ax.grid(True, axis="x", alpha=0.3)
        for side in ("left", "right", "top"):
            ax.spines[side].set_visible(False)
    if panels:
        panels[-1][0].set_xlabel("date (UTC)", fontsize=8, labelpad=2)
    handles = []
    for kind in KINDS:
        if kind not in drawn:
            continue
        text = LABELS[kind]
        if kind == "release":
            handles.append(Line2D([], [], color=COLOURS[kind], lw=1.2, label=text + " (label: satellite id)"))
        else:
            handles.append(Patch(color=COLOURS[kind], label=text))
    if handles:
        fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=8, frameon=False,
                   bbox_to_anchor=(0.5, 1 - 0.36 / H), handlelength=1.5, columnspacing=1.2)
    fig.suptitle(title, fontsize=10, y=1 - 0.08 / H, va="top")
    return fig


def _duration_text(days: float) -> str:
    if days >= 1.0:
        return f"{days:.1f} d"
    if days * 24 >= 1.0:
        return f"{days * 24:.1f} h"
    return f"{days * 1440:.0f} min"
