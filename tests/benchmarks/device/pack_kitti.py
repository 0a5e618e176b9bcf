#!/usr/bin/env python3
"""Packs KITTI odometry 04 small enough to travel to the GPU machine (64 MiB for everything that travels):
grey image_2 PNGs (and image_3 with --right, the stereo partner) and Velodyne scans cropped to the points
that project into image 2, in the same KITTI layout, so the same reader and protocol run there. Needs numpy
and PIL (Debian: python3-numpy python3-pil).

  pack_kitti.py SRC_DIR DST_DIR [--frames N] [--keep-colmap] [--right]
"""
import argparse
import os
import shutil

import numpy as np
from PIL import Image


def read_calib(path):
    calib = {}
    with open(path) as f:
        for line in f:
            if ":" not in line:
                continue
            key, values = line.split(":", 1)
            calib[key.strip()] = np.array([float(v) for v in values.split()])
    return calib


def pack_colmap(src, dst):
    """The COLMAP text model without the keypoints that have no 3D point (most of images.txt), the tracks'
    keypoint indices renumbered accordingly."""
    os.makedirs(dst, exist_ok=True)
    shutil.copy(os.path.join(src, "cameras.txt"), dst)
    remap = {}  # (image_id, old point2D index) -> new index
    out = []
    with open(os.path.join(src, "images.txt")) as f:
        lines = [l for l in f.read().splitlines()]
    body = [l for l in lines if not l.startswith("#")]
    for k in range(0, len(body) - 1, 2):
        header, points = body[k], body[k + 1].split()
        image_id = int(header.split()[0])
        kept = []
        for j in range(len(points) // 3):
            x, y, pid = points[3 * j], points[3 * j + 1], points[3 * j + 2]
            if pid != "-1":
                remap[(image_id, j)] = len(kept)
                kept.append(f"{x} {y} {pid}")
        out += [header, " ".join(kept)]
    with open(os.path.join(dst, "images.txt"), "w") as f:
        f.write("\n".join(out) + "\n")
    with open(os.path.join(src, "points3D.txt")) as f, open(os.path.join(dst, "points3D.txt"), "w") as g:
        for line in f:
            if line.startswith("#"):
                continue
            v = line.split()
            track = v[8:]
            new = []
            for j in range(0, len(track), 2):
                image_id, idx = int(track[j]), int(track[j + 1])
                new += [str(image_id), str(remap[(image_id, idx)])]
            g.write(" ".join(v[:8] + new) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("src")
    ap.add_argument("dst")
    ap.add_argument("--frames", type=int, default=0, help="0 = all")
    ap.add_argument("--keep-colmap", action="store_true")
    ap.add_argument("--right", action="store_true", help="also image_3, grey")
    args = ap.parse_args()
    os.makedirs(os.path.join(args.dst, "image_2"), exist_ok=True)
    if args.right:
        os.makedirs(os.path.join(args.dst, "image_3"), exist_ok=True)
    os.makedirs(os.path.join(args.dst, "velodyne"), exist_ok=True)
    os.makedirs(os.path.join(args.dst, "poses"), exist_ok=True)
    shutil.copy(os.path.join(args.src, "calib.txt"), args.dst)
    shutil.copy(os.path.join(args.src, "times.txt"), args.dst)
    for p in os.listdir(os.path.join(args.src, "poses")):
        shutil.copy(os.path.join(args.src, "poses", p), os.path.join(args.dst, "poses"))
    if args.keep_colmap:
        pack_colmap(os.path.join(args.src, "colmap_sparse"), os.path.join(args.dst, "colmap_sparse"))
    calib = read_calib(os.path.join(args.src, "calib.txt"))
    P2 = calib["P2"].reshape(3, 4)
    Tr = np.vstack([calib["Tr"].reshape(3, 4), [0, 0, 0, 1]])
    names = sorted(os.listdir(os.path.join(args.src, "image_2")))
    if args.frames:
        names = names[: args.frames]
    kept = total = 0
    for name in names:
        stem = os.path.splitext(name)[0]
        img = Image.open(os.path.join(args.src, "image_2", name)).convert("L")
        img.save(os.path.join(args.dst, "image_2", name), optimize=True)
        if args.right:
            right = Image.open(os.path.join(args.src, "image_3", name)).convert("L")
            right.save(os.path.join(args.dst, "image_3", name), optimize=True)
        w, h = img.size
        pts = np.fromfile(os.path.join(args.src, "velodyne", stem + ".bin"), dtype=np.float32).reshape(-1, 4)
        xyz1 = np.hstack([pts[:, :3], np.ones((len(pts), 1), np.float32)]).astype(np.float64)
        cam = (P2 @ (Tr @ xyz1.T)).T
        z = cam[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = cam[:, 0] / z
            v = cam[:, 1] / z
        keep = (z > 0.05) & (u > -5) & (u < w + 5) & (v > -5) & (v < h + 5)
        pts[keep].astype(np.float32).tofile(os.path.join(args.dst, "velodyne", stem + ".bin"))
        kept += int(keep.sum())
        total += len(pts)
    print(f"packed {len(names)} frames into {args.dst}: {kept} of {total} LiDAR points kept")


if __name__ == "__main__":
    main()
