dataset:
  first_frame: 2
  format: kitti_raw
fuzz:
  scale: 1e-3
  inner:
    flag: yes
    count: -7
    ratio: .inf
    length: 2.5
    seed: 42
    name: "a b"
    up: -y
  outer:
    inner:
      up: z
