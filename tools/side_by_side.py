#!/usr/bin/env python3
"""Puts PNG images side by side with a title over each.

    python3 tools/side_by_side.py OUT.png "title 1" in1.png "title 2" in2.png ...
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    args = sys.argv[1:]
    if len(args) < 3 or len(args) % 2 == 0:
        sys.exit("usage: side_by_side.py OUT.png TITLE IMAGE [TITLE IMAGE ...]")
    out, pairs = args[0], list(zip(args[1::2], args[2::2]))
    fig, axes = plt.subplots(1, len(pairs), figsize=(3.2 * len(pairs), 3.5))
    for ax, (title, path) in zip(axes if len(pairs) > 1 else [axes], pairs):
        ax.imshow(mpimg.imread(path))
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
