"""The experiment's PNG plots (matplotlib, Agg backend: no display needed):
- success_vs_loss.png: success rate vs link loss, one line per delay (Wilson 95 % bars), one
  panel per transport/vendor/arena/qos series;
- mission_time_vs_delay.png: median mission time vs link delay, one line per loss;
- latency_cdf.png: CDF of the message latency per QoS variant (DDS runs), one panel per vendor;
- inproc_vs_dds.png: success rate and median mission time of the same cells, in-process vs
  each DDS vendor.
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

from . import summary  # noqa: E402


def _f(x):
    return summary._float(x)


def _series(cells, key_fn):
    out = {}
    for c in cells:
        out.setdefault(key_fn(c), []).append(c)
    return out


def _label(c):
    qos = "" if c["qos"] == "-" else f" qos {c['qos']}"
    vendor = "" if c["vendor"] == "-" else f" {c['vendor']}"
    return f"{c['transport']}{vendor} {c['arena']}{qos}"


def _finish(ax, title, xlabel, ylabel, legend_title):
    ax.set_title(title, fontsize=9)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(title=legend_title, fontsize=7, title_fontsize=7)


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=90, bbox_inches="tight")  # legends placed outside the axes too
    plt.close(fig)


def _grid(n):
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat)


def success_vs_loss(cells, path):
    panels = _series(cells, _label)
    fig, axes = _grid(len(panels))
    for ax, (title, group) in zip(axes, panels.items()):
        lines = sorted(_series(group, lambda c: _f(c["link_delay_ms"])).items())
        for i, (delay, line) in enumerate(lines):
            line.sort(key=lambda c: _f(c["link_loss"]))
            # Lines side by side by a fraction of a point, so equal rates stay visible.
            x = [100 * _f(c["link_loss"]) + 0.4 * (i - (len(lines) - 1) / 2) for c in line]
            y = [c["success_rate"] for c in line]
            err = [[c["success_rate"] - c["wilson_lo"] for c in line],
                   [c["wilson_hi"] - c["success_rate"] for c in line]]
            ax.errorbar(x, y, yerr=err, marker="o", capsize=3, label=f"{delay:g} ms")
        ax.set_ylim(-0.05, 1.05)
        _finish(ax, title, "loss per link (%)", "success rate", "delay per link")
    _save(fig, path)


def mission_time_vs_delay(cells, path):
    panels = _series(cells, _label)
    fig, axes = _grid(len(panels))
    for ax, (title, group) in zip(axes, panels.items()):
        for loss, line in sorted(_series(group, lambda c: _f(c["link_loss"])).items()):
            line = sorted((c for c in line if c["median_sim_time_s"] is not None),
                          key=lambda c: _f(c["link_delay_ms"]))
            ax.plot([_f(c["link_delay_ms"]) for c in line],
                    [c["median_sim_time_s"] for c in line], marker="o",
                    label=f"{100 * loss:g} %")
        _finish(ax, title, "delay per link (ms)", "median mission time (sim s)", "loss per link")
    _save(fig, path)


def latency_cdf(rows, out_dir, path):
    dds = [r for r in rows if r["transport"] == "dds"]
    panels = _series(dds, lambda r: r["vendor"])
    fig, axes = _grid(max(len(panels), 1))
    if not panels:
        axes[0].text(0.5, 0.5, "no DDS runs: latencies are measured over DDS only",
                     ha="center", va="center", fontsize=9)
        axes[0].set_axis_off()
    for ax, (vendor, group) in zip(axes, panels.items()):
        for qos, runs in _series(group, lambda r: r["qos"]).items():
            lat = sorted(v for r in runs for v in summary.read_latencies(out_dir, r["run_id"]))
            if lat:
                ax.plot(lat, [(i + 1) / len(lat) for i in range(len(lat))],
                        label=f"{qos} ({len(lat)} msgs)")
        ax.set_xscale("symlog", linthresh=100)
        _finish(ax, f"dds {vendor}: all cells pooled", "latency, publication to receipt (sim ms)",
                "fraction of messages", "QoS variant")
    _save(fig, path)


def inproc_vs_dds(cells, path):
    def key(c):
        return (c["arena"], _f(c["link_delay_ms"]), _f(c["link_jitter_ms"]), _f(c["link_loss"]))
    inproc = {key(c): c for c in cells if c["transport"] == "inproc"}
    dds = [c for c in cells if c["transport"] == "dds" and key(c) in inproc]
    series = _series(dds, lambda c: f"dds {c['vendor']} qos {c['qos']}")
    cell_keys = sorted({key(c) for c in dds})
    # One above the other, each wide enough for every group of bars; one distinct colour per
    # series (tab20: up to 20).
    fig, (ax_s, ax_t) = plt.subplots(2, 1, figsize=(max(11.0, 0.9 * len(cell_keys)), 7.5))
    colours = plt.get_cmap("tab20").colors
    labels = [f"{a}\n{d:g}ms {100 * l:g}%" for a, d, _, l in cell_keys]
    width = 0.8 / (len(series) + 1)
    for i, (name, group) in enumerate([("inproc", [inproc[k] for k in cell_keys])] +
                                      [(n, g) for n, g in series.items()]):
        by = {key(c): c for c in group}
        xs = [j + i * width for j in range(len(cell_keys))]
        colour = colours[i % len(colours)]
        ax_s.bar(xs, [by[k]["success_rate"] if k in by else 0 for k in cell_keys], width,
                 label=name, color=colour)
        ax_t.bar(xs, [(by[k]["median_sim_time_s"] or 0) if k in by else 0 for k in cell_keys],
                 width, label=name, color=colour)
    for ax, ylabel in ((ax_s, "success rate"), (ax_t, "median mission time (sim s)")):
        ax.set_xticks([j + 0.4 - width / 2 for j in range(len(cell_keys))])
        ax.set_xticklabels(labels, fontsize=7)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3, axis="y")
    ax_s.set_ylim(0, 1.05)
    ax_t.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    if not cell_keys:
        ax_s.set_title("no cell ran on both transports", fontsize=9)
    fig.suptitle("in-process channel vs DDS, same cells (delay, loss per link)", fontsize=10)
    _save(fig, path)


def write_all(cells, rows, out_dir):
    """Writes the four PNGs into out_dir; returns their paths."""
    paths = {name: os.path.join(out_dir, name + ".png") for name in
             ("success_vs_loss", "mission_time_vs_delay", "latency_cdf", "inproc_vs_dds")}
    success_vs_loss(cells, paths["success_vs_loss"])
    mission_time_vs_delay(cells, paths["mission_time_vs_delay"])
    latency_cdf(rows, out_dir, paths["latency_cdf"])
    inproc_vs_dds(cells, paths["inproc_vs_dds"])
    return list(paths.values())
