"""Make the figure gallery in docs/gallery/ (and the README's demo figure).

    python docs/gallery.py            # needs matplotlib: pip install -e ".[plot,svg]"

Every image is drawn by the public functions of ``convexrope.plotting`` (the
demo figure by ``convexrope demo``'s own code), so the gallery shows exactly
what the library and the command line draw.  ``index.md`` lists the images
with the command that makes each one.
"""

from __future__ import annotations

from pathlib import Path

import convexrope
from convexrope import io, plotting
from convexrope.examples import BRACKET, HOOK, SPIRAL, YOKE
from convexrope.grasp import Gripper, grasps
from convexrope.plotting import demo_figure

HERE = Path(__file__).resolve().parent
OUT = HERE / "gallery"
ROOT = HERE.parent
DPI = 90


def main() -> None:
    OUT.mkdir(exist_ok=True)
    entries = []

    def save(fig, name, caption, command):
        path = OUT / name
        plotting.save(fig, path, dpi=DPI)
        entries.append((name, caption, command))
        print(path.relative_to(ROOT))

    yoke, hook = convexrope.ropes(YOKE), convexrope.ropes(HOOK)
    gs = {"yoke": grasps(yoke, Gripper(), top=5), "hook": grasps(hook, Gripper(), top=5)}
    save(demo_figure({"yoke": yoke, "hook": hook}, gs, dpi=DPI), "demo.png",
         "The demo: the yoke's best distinct grasps (two of them on virtual surfaces, "
         "Fig. 1), the ropes, free arc, obstructing vertices and shadows of a pocket "
         "vertex (Figs. 2, 4, 7), the CCW rope tree (Figs. 5-6), every free arc, and the "
         "hook's tip vertex.", "convexrope demo")
    save(plotting.figure(convexrope.ropes(BRACKET), ["polygon", "arcs"], dpi=DPI),
         "bracket.png", "The built-in bracket: polygon, convex hull and the free arc of "
         "every vertex.", "convexrope plot -k polygon -k arcs -o bracket.png")
    save(plotting.figure(yoke, "trees", dpi=DPI), "trees.png",
         "The looped CCW and CW rope trees of the yoke (Figs. 5-6): an arrow from each "
         "vertex's source to the vertex, the loop around the hull in blue.",
         "convexrope plot --example yoke -k trees -o trees.png")
    save(plotting.figure(yoke, "grasps", top=4, dpi=DPI), "grasps.png",
         "The four best grasps of the yoke as jaws with palm, best first (#1, #2: the same "
         "grasp approached from both sides).",
         "convexrope plot --example yoke -k grasps --top 4 -o grasps.png")
    spiral = convexrope.ropes(SPIRAL)
    save(plotting.figure(spiral, ["vertex", "arcs"], dpi=DPI), "spiral.png",
         "A spiral pocket (Fig. 3-like): the rope into the pocket winds around its lips; "
         "the innermost vertices are hidden.",
         "convexrope plot --example spiral -k vertex -k arcs -o spiral.png")
    svg = io.read(ROOT / "examples" / "hook.svg", tolerance=0.2, flip_y=True)
    r = convexrope.ropes(svg[0].vertices)
    save(plotting.figure(r, ["vertex", "ccw-tree"], dpi=DPI, title="examples/hook.svg "
                         "(arcs flattened to 0.2 mm)"), "hook-svg.png",
         "Read from an SVG path with elliptical arcs, flattened to 0.2 mm.",
         "convexrope plot examples/hook.svg --flip-y --tolerance 0.2 -k vertex -k ccw-tree "
         "-o hook-svg.png")

    lines = ["# Gallery", "", "Made by `python docs/gallery.py`; each image with the command "
             "that draws it.", ""]
    for name, caption, command in entries:
        lines += [f"## {name}", "", f"![{name}]({name})", "", caption, "", "```bash",
                  command, "```", ""]
    (OUT / "index.md").write_text("\n".join(lines))


if __name__ == "__main__":
    main()
