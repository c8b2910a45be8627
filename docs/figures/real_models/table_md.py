#!/usr/bin/env python3
"""Turns hatch-mapping-quality's JSON table into the Markdown table of docs/real_models.md."""
import json
import sys


def spread(row, key, digits):
    s = row.get(key)
    if not s:
        return "–", "–", "–"
    return (f"{s['median']:.{digits}f}", f"{s['p90']:.{digits}f}", f"{s['ratio']:.2f}")


def length(row):
    s = row.get("stroke_length")
    if not s:
        return "–", "–", "–"
    return f"{s['median']:.0f}", f"{s['p10']:.0f}", f"{row['ends_per_1000px']:.1f}"


def main(path):
    table = json.load(open(path))
    print("| model | triangles | mapping | cells measured / covered | width median (px) "
          "| width p90 | p90 / median | spacing median (px) | spacing p90 / median "
          "| angle to field median (°) | angle p90 (°) | angle to raw curvature median (°) "
          "| raw p90 (°) | stroke length median (px) | length p10 | ends per 1000 px |")
    print("| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
          "| ---: | ---: | ---: | ---: | ---: |")
    for row in table["rows"]:
        mapping = row["mapping"] + ("*" if "note" in row else "")
        head = f"| {row['model']} | {row['triangles']} | {mapping} "
        if "skipped" in row:
            print(head + f"| {row['skipped']} | | | | | | | | | | | | |")
            continue
        if row["cells"] == 0:
            print(head + f"| 0 / {row['covered_cells']} | no strokes resolved "
                  "| | | | | | | | | | |")
            continue
        wm, wp, wr = spread(row, "width", 2)
        sm, _, sr = spread(row, "spacing", 2)
        am, ap, _ = spread(row, "angle_to_field", 1)
        km, kp, _ = spread(row, "angle_to_curvature", 1)
        lm, lp, ends = length(row)
        print(head + f"| {row['cells']} / {row['covered_cells']} | {wm} | {wp} | {wr} "
              f"| {sm} | {sr} | {am} | {ap} | {km} | {kp} | {lm} | {lp} | {ends} |")


if __name__ == "__main__":
    main(sys.argv[1])
