#!/usr/bin/python3
"""A renderer for `shadeproof run --backend 'cmd:…'`: writes a constant image of the scene's size.

    constant_renderer.py SCENE.json OUT.exr [R G B]

It shows the contract of a cmd backend: read the scene JSON, write a float32 OpenEXR with
R, G, B (and here A = 1: every pixel covered), exit 0; or exit 4 with the reason on stderr
when the scene needs what this renderer cannot do (here: a scene with "trace": true). The
EXR is written by hand (scanline, no compression), so nothing beyond Python is needed.
"""
import json
import struct
import sys

NOT_EXPRESSIBLE = 4


def attribute(name, kind, data):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(data)) + data


def write_exr(path, width, height, channels):
    """channels: {name: value} constant FLOAT channels, written in EXR's sorted order."""
    names = sorted(channels)
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for n in names) + b"\0"
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = (b"\x76\x2f\x31\x01" + struct.pack("<i", 2)
              + attribute("channels", "chlist", chlist)
              + attribute("compression", "compression", b"\0")
              + attribute("dataWindow", "box2i", box)
              + attribute("displayWindow", "box2i", box)
              + attribute("lineOrder", "lineOrder", b"\0")
              + attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0))
              + attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
              + attribute("screenWindowWidth", "float", struct.pack("<f", 1.0))
              + b"\0")
    row = b"".join(struct.pack("<f", channels[n]) * width for n in names)
    line = lambda y: struct.pack("<ii", y, len(row)) + row
    first = len(header) + 8 * height
    offsets = b"".join(struct.pack("<Q", first + y * (8 + len(row))) for y in range(height))
    with open(path, "wb") as f:
        f.write(header + offsets + b"".join(line(y) for y in range(height)))


def main(argv):
    if len(argv) not in (3, 6):
        print("usage: constant_renderer.py SCENE.json OUT.exr [R G B]", file=sys.stderr)
        return 2
    scene_path, out_path = argv[1], argv[2]
    colour = [float(v) for v in argv[3:6]] if len(argv) == 6 else [0.5, 0.5, 0.5]
    try:
        with open(scene_path, encoding="utf-8") as f:
            scene = json.load(f)
    except (OSError, ValueError) as e:
        print(f"{scene_path}: {e}", file=sys.stderr)
        return 2
    if scene.get("trace", False):
        print("constant_renderer cannot trace rays (the scene asks for \"trace\": true)",
              file=sys.stderr)
        return NOT_EXPRESSIBLE
    camera = scene.get("camera", {})
    width, height = int(camera.get("width", 256)), int(camera.get("height", 256))
    write_exr(out_path, width, height, {"R": colour[0], "G": colour[1], "B": colour[2], "A": 1.0})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
