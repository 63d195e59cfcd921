#!/usr/bin/env python3
"""Draws bench/radiosity_growth.sh's table as an SVG: solve seconds against elements, log-log,
one line per solver, with guides of slope 1 (n) and 2 (n^2) through the first hierarchical point.
Plain SVG (no plotting library): python3 bench/radiosity_growth_plot.py growth.tsv > growth.svg"""
import math
import sys

W, H, L, R, T, B = 560, 380, 70, 150, 20, 50  # size and margins


def main():
    rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
    head, rows = rows[0], rows[1:]
    col = {k: i for i, k in enumerate(head)}
    series = {}
    for r in rows:
        series.setdefault(r[col["solver"]], []).append((int(r[col["elements"]]), float(r[col["solve_s"]])))
    xs = [x for s in series.values() for x, _ in s]
    ys = [y for s in series.values() for _, y in s]
    x0, x1 = 10 ** math.floor(math.log10(min(xs))), 10 ** math.ceil(math.log10(max(xs)))
    y0, y1 = 10 ** math.floor(math.log10(min(ys))), 10 ** math.ceil(math.log10(max(ys) * 3))

    def px(x):
        return L + (W - L - R) * (math.log10(x) - math.log10(x0)) / (math.log10(x1) - math.log10(x0))

    def py(y):
        return H - B - (H - T - B) * (math.log10(y) - math.log10(y0)) / (math.log10(y1) - math.log10(y0))

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    d = x0
    while d <= x1:
        out.append(f'<line x1="{px(d):.1f}" y1="{T}" x2="{px(d):.1f}" y2="{H - B}" stroke="#ddd"/>')
        out.append(f'<text x="{px(d):.1f}" y="{H - B + 16}" text-anchor="middle">{d:g}</text>')
        d *= 10
    d = y0
    while d <= y1:
        out.append(f'<line x1="{L}" y1="{py(d):.1f}" x2="{W - R}" y2="{py(d):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{L - 6}" y="{py(d) + 4:.1f}" text-anchor="end">{d:g}</text>')
        d *= 10
    out.append(f'<text x="{(L + W - R) / 2}" y="{H - 12}" text-anchor="middle">elements</text>')
    out.append(f'<text x="16" y="{(T + H - B) / 2}" transform="rotate(-90 16 {(T + H - B) / 2})" '
               'text-anchor="middle">solve seconds (2 threads)</text>')
    colours = {"hierarchical": "#1f77b4", "progressive": "#d62728", "gauss-seidel": "#2ca02c"}
    first = sorted(series.get("hierarchical", []))[:1]
    for slope, dash in ((1, "4 3"), (2, "1 3")):
        if not first:
            break
        (ex, ey), xe = first[0], x1
        ye = ey * (xe / ex) ** slope
        if ye > y1:
            xe, ye = ex * (y1 / ey) ** (1 / slope), y1
        out.append(f'<line x1="{px(ex):.1f}" y1="{py(ey):.1f}" x2="{px(xe):.1f}" y2="{py(ye):.1f}" stroke="#888" '
                   f'stroke-dasharray="{dash}"/>')
        out.append(f'<text x="{px(xe) + 4:.1f}" y="{py(ye) + 4:.1f}" fill="#666">{"n" if slope == 1 else "n²"}</text>')
    for k, (name, pts) in enumerate(sorted(series.items())):
        pts.sort()
        c = colours.get(name, "black")
        out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>'
                   % (c, " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)))
        for x, y in pts:
            out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{c}"/>')
        out.append(f'<text x="{W - R + 10}" y="{T + 20 + 18 * k}" fill="{c}">{name}</text>')
    out.append("</svg>")
    print("\n".join(out))


main()
