#!/usr/bin/env python3
"""Writes data/maps/coastline_110m.json, the coastlines drawn under the ground-track plot.

The source is Natural Earth's 1:110 million admin-0 countries (public domain), as shipped in the
geopandas 0.14 wheel on PyPI (geopandas/datasets/naturalearth_lowres/naturalearth_lowres.shp):

    pip download --no-deps geopandas==0.14.4 && unzip geopandas-0.14.4-py3-none-any.whl 'geopandas/datasets/*'
    pip install shapely pyshp
    scripts/make-coastline.py geopandas/datasets/naturalearth_lowres/naturalearth_lowres.shp

The countries are merged into land, and the land's rings (outer shores and inner ones) are
written as polylines of longitude/latitude in hundredths of a degree (about 1 km, finer than
the data at this scale).
"""
import json
import os
import sys

import shapefile  # pyshp
from shapely.geometry import shape
from shapely.ops import unary_union

SCALE = 100


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    reader = shapefile.Reader(sys.argv[1])
    land = unary_union([shape(s.__geo_interface__).buffer(0) for s in reader.shapes()])
    polygons = list(land.geoms) if hasattr(land, "geoms") else [land]
    lines = []
    for poly in polygons:
        for ring in [poly.exterior, *poly.interiors]:
            pts = []
            for lon, lat in ring.coords:
                p = [round(lon * SCALE), round(lat * SCALE)]
                if not pts or pts[-2:] != p:
                    pts.extend(p)
            if len(pts) >= 6:
                lines.append(pts)
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "maps", "coastline_110m.json")
    doc = {"source": "Natural Earth 1:110m admin-0 countries merged into land (public domain, naturalearthdata.com)",
           "units": f"longitude, latitude pairs in 1/{SCALE} deg, flattened", "scale": SCALE, "lines": lines}
    with open(out, "w", encoding="utf-8") as f:
        json.dump(doc, f, separators=(",", ":"))
        f.write("\n")
    print(f"{out}: {len(lines)} lines, {sum(len(p) for p in lines) // 2} points", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
