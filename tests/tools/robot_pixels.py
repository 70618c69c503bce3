#!/usr/bin/python3
"""Counts the pixels of the moving robot in replay screenshots, for tests/test_replay.cpp.

Usage: robot_pixels.py A.png B.png
Prints "a N_A" (robot pixels in A), "b N_B" and "moved N" (pixels that are robot in exactly one
of them), one a line. A robot pixel is the orange of rnsplan replay's moving bodies (#ff8c1a,
lit: green about half of red, little blue), which neither the grey-blue base, the grey obstacles,
the background nor the controls have. Uses Debian's python3-pil.
"""
import sys

from PIL import Image


def robot_mask(path):
    image = Image.open(path).convert("RGB")
    return {(x, y) for (x, y) in ((i % image.width, i // image.width) for i in range(image.width * image.height))
            if is_robot(image.getpixel((x, y)))}, image.size


def is_robot(rgb):
    r, g, b = rgb
    return r > 60 and 0.3 * r < g < 0.75 * r and b < 0.3 * r


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    (a, size_a), (b, size_b) = robot_mask(argv[0]), robot_mask(argv[1])
    if size_a != size_b:
        print("screenshots differ in size", file=sys.stderr)
        return 2
    print(f"a {len(a)}\nb {len(b)}\nmoved {len(a ^ b)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
