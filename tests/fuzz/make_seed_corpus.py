#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/) from small real samples.

    tests/fuzz/make_seed_corpus.py --urbanmvs build/sdk/cli/urbanmvs [--data ../shared/data]

The seeds are pieces of the KITTI samples (see ../shared/data/README.md; CC BY-NC-SA 3.0: KITTI,
Geiger et al., IJRR 2013) cut small, and files that `urbanmvs simulate`, `depth` and `reconstruct`
write for a tiny synthetic street. Cuts keep the formats valid (counts and references agree), so
the fuzzers start from inputs the readers accept. JPEG seeds need cjpeg (libjpeg-turbo-progs).
Only the standard library is used: the PNG cuts are decoded and encoded here with zlib.
"""

import argparse
import os
import shutil
import struct
import subprocess
import tempfile
import zlib

SEPARATOR = b"\n--urbanmvs-fuzz-next-file--\n"  # fuzz_input.h: kFileSeparator


def read(path):
    with open(path, "rb") as f:
        return f.read()


def head_lines(data, n):
    return b"".join(data.splitlines(keepends=True)[:n])


class Corpus:
    def __init__(self, root):
        self.root = root

    def add(self, target, name, data):
        folder = os.path.join(self.root, target)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data)


# ---- PNG, enough for KITTI's 8-bit RGB files and the crops written from them --------------------

def png_decode(data):
    """(width, height, channels, bit depth, rows of bytes) of a non-interlaced PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, color, _, _, interlace = header
    assert interlace == 0 and color in (0, 2, 6)
    channels = {0: 1, 2: 3, 6: 4}[color]
    bpp = channels * depth // 8
    stride = width * bpp
    raw = zlib.decompress(idat)
    rows, previous = [], bytearray(stride)
    for y in range(height):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        kind, row = line[0], bytearray(line[1:])
        for i in range(stride):
            a = row[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                row[i] = (row[i] + a) & 255
            elif kind == 2:
                row[i] = (row[i] + b) & 255
            elif kind == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(row))
        previous = row
    return width, height, channels, depth, rows


def png_encode(width, height, color, depth, rows, palette=None):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth,
                                                              color, 0, 0, 0))
    if palette is not None:
        out += chunk(b"PLTE", b"".join(palette))
    out += chunk(b"IDAT", zlib.compress(b"".join(b"\0" + r for r in rows), 9))
    return out + chunk(b"IEND", b"")


def crop_rgb(rows, x0, y0, w, h):
    return [r[3 * x0:3 * (x0 + w)] for r in rows[y0:y0 + h]]


def grey(rgb_row):
    return bytes((299 * rgb_row[i] + 587 * rgb_row[i + 1] + 114 * rgb_row[i + 2]) // 1000
                 for i in range(0, len(rgb_row), 3))


def image_seeds(corpus, kitti_png, street):
    width, _, channels, depth, rows = png_decode(read(kitti_png))
    assert channels == 3 and depth == 8
    w, h = 16, 8
    rgb = crop_rgb(rows, 600, 150, w, h)
    grey_rows = [grey(r) for r in rgb]
    t = "image_fuzzer"
    corpus.add(t, "kitti04_crop_rgb.png", png_encode(w, h, 2, 8, rgb))
    corpus.add(t, "kitti04_crop_grey.png", png_encode(w, h, 0, 8, grey_rows))
    corpus.add(t, "kitti04_crop_rgba.png", png_encode(
        w, h, 6, 8, [b"".join(r[i:i + 3] + b"\xc0" for i in range(0, len(r), 3)) for r in rgb]))
    corpus.add(t, "kitti04_crop_grey16.png", png_encode(
        w, h, 0, 16, [b"".join(struct.pack(">H", v * 257) for v in r) for r in grey_rows]))
    # A palette of the crop's four grey levels.
    levels = [bytes([64 * k + 32] * 3) for k in range(4)]
    corpus.add(t, "kitti04_crop_palette.png", png_encode(
        w, h, 3, 8, [bytes(v // 64 for v in r) for r in grey_rows], palette=levels))
    corpus.add(t, "street_image.png", read(os.path.join(street, "image_2/000000.png")))
    corpus.add(t, "street_labels.png", read(os.path.join(street, "labels_gt/000000.png")))
    if shutil.which("cjpeg"):
        with tempfile.TemporaryDirectory() as tmp:
            ppm = os.path.join(tmp, "crop.ppm")
            pgm = os.path.join(tmp, "crop.pgm")
            with open(ppm, "wb") as f:
                f.write(b"P6 %d %d 255\n" % (w, h) + b"".join(rgb))
            with open(pgm, "wb") as f:
                f.write(b"P5 %d %d 255\n" % (w, h) + b"".join(grey_rows))
            for name, args, source in [("kitti04_crop.jpg", [], ppm),
                                       ("kitti04_crop_progressive.jpg", ["-progressive"], ppm),
                                       ("kitti04_crop_grey.jpg", [], pgm)]:
                jpeg = subprocess.run(["cjpeg", "-quality", "75"] + args + [source],
                                      check=True, capture_output=True).stdout
                corpus.add(t, name, jpeg)
    else:
        print("cjpeg not found: no JPEG seeds (apt-get install libjpeg-turbo-progs)")


# ---- Depth and normal maps -------------------------------------------------------------------------

def colmap_array(data):
    header_end = 0
    for _ in range(3):
        header_end = data.index(b"&", header_end) + 1
    w, h, c = (int(v) for v in data[:header_end - 1].split(b"&"))
    values = struct.unpack("<%df" % (w * h * c), data[header_end:])
    return w, h, c, values  # channel-planar


def colmap_array_crop(data, x0, y0, w, h):
    width, height, c, values = colmap_array(data)
    out = [values[k * width * height + y * width + x]
           for k in range(c) for y in range(y0, y0 + h) for x in range(x0, x0 + w)]
    return b"%d&%d&%d&" % (w, h, c) + struct.pack("<%df" % len(out), *out)


def pfm_crop(data, x0, y0, w, h):
    head = data.split(b"\n", 3)
    kind, (width, height), scale = head[0], map(int, head[1].split()), float(head[2])
    c = 3 if kind == b"PF" else 1
    fmt = "<" if scale < 0 else ">"
    values = struct.unpack(fmt + "%df" % (width * height * c), head[3])
    rows = [values[y * width * c:(y + 1) * width * c] for y in range(height)]  # bottom to top
    cut = [v for r in rows[y0:y0 + h] for v in r[x0 * c:(x0 + w) * c]]
    return kind + b"\n%d %d\n%s\n" % (w, h, head[2]) + struct.pack(fmt + "%df" % len(cut), *cut)


def depth_seeds(corpus, street, depth_dir):
    t = "depth_map_fuzzer"
    corpus.add(t, "street_depth_gt.png", read(os.path.join(street, "depth_gt/000000.png")))
    depth_bin = read(os.path.join(depth_dir, "depth/000000.depth.bin"))
    corpus.add(t, "street_depth_8x4.bin", colmap_array_crop(depth_bin, 80, 30, 8, 4))
    normal_bin = read(os.path.join(depth_dir, "normal/000000.normal.bin"))
    corpus.add(t, "street_normal_4x2.bin", colmap_array_crop(normal_bin, 80, 30, 4, 2))
    corpus.add(t, "street_normal_gt_4x2.pfm",
               pfm_crop(read(os.path.join(street, "normal_gt/000000.pfm")), 20, 6, 4, 2))
    # The depth crop as a one-channel, big-endian PFM (scale > 0).
    _, _, _, values = colmap_array(colmap_array_crop(depth_bin, 80, 30, 8, 4))
    rows = [values[y * 8:(y + 1) * 8] for y in range(4)][::-1]
    corpus.add(t, "street_depth_8x4_big_endian.pfm",
               b"Pf\n8 4\n1.0\n" + b"".join(struct.pack(">8f", *r) for r in rows))


# ---- COLMAP models ---------------------------------------------------------------------------------

def colmap_text_cut(model_dir, num_images, num_keypoints):
    """The first images of a text model with their first keypoints, and the points they see."""
    def data_lines(name):
        return [l for l in read(os.path.join(model_dir, name)).decode().split("\n")
                if l.strip() and not l.startswith("#")]
    cameras = read(os.path.join(model_dir, "cameras.txt"))
    lines = read(os.path.join(model_dir, "images.txt")).decode().split("\n")
    images, i = [], 0
    while i < len(lines) and len(images) < num_images:
        if lines[i].strip() and not lines[i].startswith("#"):
            images.append((lines[i].split(), lines[i + 1].split()[:3 * num_keypoints]))
            i += 2
        else:
            i += 1
    kept = {int(head[0]): len(points) // 3 for head, points in images}
    points_out, seen = [], set()
    for line in data_lines("points3D.txt"):
        w = line.split()
        track = [(int(w[k]), int(w[k + 1])) for k in range(8, len(w), 2)]
        track = [(i, k) for i, k in track if i in kept and k < kept[i]]
        if track:
            points_out.append(" ".join(w[:8] + ["%d %d" % e for e in track]))
            seen.add(int(w[0]))
    images_out = []
    for head, points in images:
        for k in range(2, len(points), 3):
            if int(points[k]) not in seen:
                points[k] = "-1"
        images_out.append(" ".join(head) + "\n" + " ".join(points))
    return (cameras, ("\n".join(images_out) + "\n").encode(),
            ("\n".join(points_out) + "\n").encode())


def colmap_binary(cameras, images, points):
    models = {"SIMPLE_PINHOLE": 0, "PINHOLE": 1, "SIMPLE_RADIAL": 2, "RADIAL": 3, "OPENCV": 4}
    def rows(text):
        return [l.split() for l in text.decode().split("\n") if l.strip() and not l.startswith("#")]
    cam = rows(cameras)
    out_c = struct.pack("<Q", len(cam))
    for w in cam:
        out_c += struct.pack("<IiQQ", int(w[0]), models[w[1]], int(w[2]), int(w[3]))
        out_c += struct.pack("<%dd" % (len(w) - 4), *map(float, w[4:]))
    lines = [l for l in images.decode().split("\n")]
    image_rows = []
    i = 0
    while i + 1 < len(lines):
        if lines[i].strip() and not lines[i].startswith("#"):
            image_rows.append((lines[i].split(), lines[i + 1].split()))
            i += 2
        else:
            i += 1
    out_i = struct.pack("<Q", len(image_rows))
    for head, pts in image_rows:
        out_i += struct.pack("<I7dI", int(head[0]), *map(float, head[1:8]), int(head[8]))
        out_i += head[9].encode() + b"\0" + struct.pack("<Q", len(pts) // 3)
        for k in range(0, len(pts), 3):
            out_i += struct.pack("<ddq", float(pts[k]), float(pts[k + 1]), int(pts[k + 2]))
    pts = rows(points)
    out_p = struct.pack("<Q", len(pts))
    for w in pts:
        track = w[8:]
        out_p += struct.pack("<Q3d3Bd", int(w[0]), *map(float, w[1:4]), *map(int, w[4:7]),
                             float(w[7]))
        out_p += struct.pack("<Q", len(track) // 2)
        for k in range(0, len(track), 2):
            out_p += struct.pack("<II", int(track[k]), int(track[k + 1]))
    return out_c, out_i, out_p


def colmap_seeds(corpus, kitti_model, street):
    for name, parts in [("kitti04_2images", colmap_text_cut(kitti_model, 2, 6)),
                        ("street", colmap_text_cut(os.path.join(street, "colmap_sparse"), 3, 12))]:
        corpus.add("colmap_text_fuzzer", name, SEPARATOR.join(parts))
        corpus.add("colmap_binary_fuzzer", name, SEPARATOR.join(colmap_binary(*parts)))


# ---- PLY, the map and the rig ------------------------------------------------------------------------

PLY_SIZES = {"float": 4, "uchar": 1, "double": 8}
PLY_FORMATS = {"float": "f", "uchar": "B", "double": "d"}


def ply_seeds(corpus, ply_path, num_vertices):
    data = read(ply_path)
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    props = [l.split()[1:] for l in header if l.startswith("property ")]
    stride = sum(PLY_SIZES[t] for t, _ in props)
    body = data[end:end + stride * num_vertices]
    lines = [("element vertex %d" % num_vertices) if l.startswith("element vertex") else l
             for l in header]
    corpus.add("ply_fuzzer", "street_tile_binary.ply", "\n".join(lines).encode() + body)
    fmt = "<" + "".join(PLY_FORMATS[t] for t, _ in props)
    rows = [" ".join("%.9g" % v for v in struct.unpack(fmt, body[i * stride:(i + 1) * stride]))
            for i in range(num_vertices)]
    ascii_header = [l.replace("binary_little_endian", "ascii") for l in lines if l]
    ascii_header.insert(ascii_header.index("end_header"), "element face 1")
    ascii_header.insert(ascii_header.index("end_header"), "property list uchar int vertex_indices")
    corpus.add("ply_fuzzer", "street_tile_ascii_with_face.ply",
               ("\n".join(ascii_header) + "\n" + "\n".join(rows) + "\n3 0 1 2\n").encode())


def map_seeds(corpus, map_dir):
    manifest = read(os.path.join(map_dir, "manifest.txt")).decode().split("\n")
    first = [l for l in manifest if not l.startswith("tile ") and l.strip() and l != "end"]
    tiles = [l for l in manifest if l.startswith("tile ")][:3]
    first = ["tiles %d" % len(tiles) if l.startswith("tiles ") else l for l in first]
    complete = "\n".join(first + tiles + ["end", ""])
    corpus.add("map_manifest_fuzzer", "street_complete.txt", complete.encode())
    checkpoint = (complete.replace("complete 1", "complete 0").replace("next_frame 4", "next_frame 2")
                  .replace("state -", "state state_g64.bin 1024 3735928559")
                  .replace("georeferenced 0", "georeferenced 1 49.011 8.4227 116.38"))
    corpus.add("map_manifest_fuzzer", "street_checkpoint_georeferenced.txt", checkpoint.encode())
    files = sorted((os.path.getsize(os.path.join(map_dir, l.split()[3])), l.split()[3])
                   for l in manifest if l.startswith("tile "))
    small, middle = files[0][1], files[len(files) // 2][1]
    corpus.add("tile_chunk_fuzzer", "street_one_voxel.umvc", read(os.path.join(map_dir, small)))
    corpus.add("tile_chunk_fuzzer", "street_tile.umvc", read(os.path.join(map_dir, middle)))
    # Two chunks of one tile: the reader adds the voxels of equal keys.
    corpus.add("tile_chunk_fuzzer", "street_tile_two_chunks.umvc",
               read(os.path.join(map_dir, middle)) * 2)


def numbers(line):
    return [float(v) for v in line.split(":", 1)[1].split()]


def fmt(values):
    return "[" + ", ".join("%.10g" % v for v in values) + "]"


def rig_camera(name, p, width, height):
    # P = K [I | t]: t by back substitution, the camera at -t in the rig frame.
    tz = p[11]
    ty = (p[7] - p[6] * tz) / p[5]
    tx = (p[3] - p[2] * tz) / p[0]
    return ("  - name: %s\n    width: %d\n    height: %d\n    fx: %.10g\n    fy: %.10g\n"
            "    cx: %.10g\n    cy: %.10g\n    T_parent_sensor: %s\n" %
            (name, width, height, p[0], p[5], p[2], p[6],
             fmt([1, 0, 0, -tx, 0, 1, 0, -ty, 0, 0, 1, -tz])))


def rig_seeds(corpus, odometry_calib, raw_day):
    calib = {l.split(":")[0]: numbers(l) for l in read(odometry_calib).decode().splitlines() if l}
    text = "cameras:\n" + "".join(rig_camera("cam%d" % k, calib["P%d" % k], 1226, 370)
                                  for k in range(4))
    text += "lidars:\n  - name: velodyne\n    T_parent_sensor: %s\nimus: []\ngnss: []\nframes: []\n" % (
        fmt(calib["Tr"]))
    corpus.add("rig_yaml_fuzzer", "kitti04_rig.yaml", text.encode())

    def entries(name):
        return {l.split(":")[0]: l for l in read(os.path.join(raw_day, name)).decode().splitlines()
                if ":" in l}
    cam = entries("calib_cam_to_cam.txt")
    text = "cameras:\n"
    for k in range(4):
        size = numbers(cam["S_rect_0%d" % k])
        text += rig_camera("cam%d" % k, numbers(cam["P_rect_0%d" % k]), size[0], size[1])
    def rigid(name):
        e = entries(name)
        r, t = numbers(e["R"]), numbers(e["T"])
        return fmt(r[0:3] + t[0:1] + r[3:6] + t[1:2] + r[6:9] + t[2:3])
    r = numbers(cam["R_rect_00"])
    text += ("lidars:\n  - name: velodyne\n    parent: cam0_unrectified\n    T_parent_sensor: %s\n"
             "imus:\n  - name: oxts\n    parent: velodyne\n    T_parent_sensor: %s\n"
             "    time_offset: 0\ngnss: []\nframes:\n  - name: cam0_unrectified\n"
             "    T_parent_sensor: %s\n" %
             (rigid("calib_velo_to_cam.txt"), rigid("calib_imu_to_velo.txt"),
              fmt(r[0:3] + [0] + r[3:6] + [0] + r[6:9] + [0])))
    corpus.add("rig_yaml_fuzzer", "kitti_raw_2011_09_26_rig.yaml", text.encode())


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--urbanmvs", required=True, help="the urbanmvs executable")
    parser.add_argument("--data", default=os.path.join(here, "../../../shared/data"))
    parser.add_argument("--out", default=os.path.join(here, "corpus"))
    args = parser.parse_args()
    args.urbanmvs = os.path.abspath(args.urbanmvs)
    odometry = os.path.join(args.data, "kitti_odometry_04")
    raw_day = os.path.join(args.data, "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26")
    raw_drive = os.path.join(raw_day, "2011_09_26_drive_0009_sync")
    raw_0013 = os.path.join(args.data,
                            "kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync")
    corpus = Corpus(args.out)
    with tempfile.TemporaryDirectory() as tmp:
        def run(*command):
            subprocess.run([args.urbanmvs] + list(command), check=True, cwd=tmp,
                           stdout=subprocess.DEVNULL)
        # A 48x16 street for the small files, a 192x64 one for depth and the map (PatchMatch's
        # three scales need that much); tiles of 2 m so that the map has many small ones.
        run("simulate", "street", "--frames", "3", "--width", "48", "--height", "16",
            "--supersampling", "1", "--keypoints", "12", "--normals")
        run("simulate", "big", "--frames", "4", "--width", "192", "--height", "64",
            "--supersampling", "1", "--keypoints", "20")
        with open(os.path.join(tmp, "map.yaml"), "w") as f:
            f.write("export:\n  ply: true\nmap:\n  tile_size: 2.0\n  voxel_size: 0.5\n")
        run("reconstruct", "big", "--out", "map", "--backend", "cpu", "--config", "map.yaml",
            "--quiet")
        run("depth", "big", "--out", "depth", "--backend", "cpu", "--frames", "0:1", "--quiet")
        street = os.path.join(tmp, "street")

        corpus.add("kitti_calib_fuzzer", "kitti04_calib.txt", read(os.path.join(odometry, "calib.txt")))
        corpus.add("kitti_calib_fuzzer", "street_calib.txt", read(os.path.join(street, "calib.txt")))
        corpus.add("kitti_raw_calib_fuzzer", "kitti_raw_2011_09_26", SEPARATOR.join(
            read(os.path.join(raw_day, name)) for name in
            ["calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"]))
        corpus.add("kitti_poses_fuzzer", "kitti04_poses_4_lines.txt",
                   head_lines(read(os.path.join(odometry, "poses/04.txt")), 4))
        corpus.add("kitti_poses_fuzzer", "street_poses.txt", read(os.path.join(street, "poses/00.txt")))
        corpus.add("kitti_times_fuzzer", "kitti04_times_4_lines.txt",
                   head_lines(read(os.path.join(odometry, "times.txt")), 4))
        corpus.add("kitti_times_fuzzer", "kitti_raw_0009_timestamps_4_lines.txt",
                   head_lines(read(os.path.join(raw_drive, "image_02/timestamps.txt")), 4))
        corpus.add("kitti_times_fuzzer", "street_times.txt", read(os.path.join(street, "times.txt")))
        corpus.add("kitti_velodyne_fuzzer", "kitti04_000000_32_points.bin",
                   read(os.path.join(odometry, "velodyne/000000.bin"))[:32 * 16])
        corpus.add("kitti_velodyne_fuzzer", "kitti_raw_0009_0000000000_32_points.bin",
                   read(os.path.join(raw_drive, "velodyne_points/data/0000000000.bin"))[:32 * 16])
        corpus.add("oxts_fuzzer", "kitti_raw_0009_0000000000.txt",
                   read(os.path.join(raw_drive, "oxts/data/0000000000.txt")))
        corpus.add("oxts_fuzzer", "kitti_raw_0013_0000000000.txt",
                   read(os.path.join(raw_0013, "oxts/data/0000000000.txt")))
        colmap_seeds(corpus, os.path.join(odometry, "colmap_sparse"), street)
        image_seeds(corpus, os.path.join(odometry, "image_2/000000.png"), street)
        depth_seeds(corpus, street, os.path.join(tmp, "depth"))
        ply_dir = os.path.join(tmp, "map/export/pointcloud_map")
        largest = max((os.path.getsize(os.path.join(ply_dir, f)), f)
                      for f in os.listdir(ply_dir) if f.endswith(".ply"))[1]
        ply_seeds(corpus, os.path.join(ply_dir, largest), 6)
        map_seeds(corpus, os.path.join(tmp, "map"))
        rig_seeds(corpus, os.path.join(odometry, "calib.txt"), raw_day)
        for name in ["default.yaml", "kitti.yaml"]:
            corpus.add("config_fuzzer", name, read(os.path.join(here, "../../configs", name)))
        # config_fuzzer's own section: every kind of field the config reader has, nested.
        corpus.add("config_fuzzer", "field_kinds.yaml", (
            "dataset:\n  first_frame: 2\n  format: kitti_raw\nfuzz:\n  scale: 1e-3\n  inner:\n"
            "    flag: yes\n    count: -7\n    ratio: .inf\n    length: 2.5\n    seed: 42\n"
            "    name: \"a b\"\n    up: -y\n  outer:\n    inner:\n      up: z\n").encode())


if __name__ == "__main__":
    main()
