# UrbanMVS default configuration: the paper's parameters (../shared/reference/ALGORITHM.md, "Parameters of the paper").
# Every key mirrors a field of an Options struct (the header named in each section says what it means);
# unknown keys are errors. Omitted keys keep these defaults.

# io::DatasetOptions (sdk/io/include/urbanmvs/io/dataset.h): which frames of which recording.
dataset:
  format: auto          # auto | kitti_odometry | kitti_raw
  first_frame: 0        # first frame number, >= 0
  last_frame: -1        # last frame number, inclusive; -1 = to the end
  step: 1               # every step-th frame, >= 1
  camera: 2             # reference camera (KITTI: 2 = left colour)
  load_images: true
  grey: false           # PatchMatch converts to grey itself; colour is kept for fused point colours
  load_right: false     # the stereo partner (needed by the stereo seed provider)
  load_scans: false     # LiDAR scans (needed by the LiDAR seed provider and by evaluation)
  poses_path: ""        # KITTI odometry: "" = poses/*.txt or poses.txt
  mask_dir: ""          # "" = no masks; else <mask_dir>/<image name>.png, 0 = ignore the pixel (COLMAP)

# mvs::PatchMatchOptions (sdk/mvs/include/urbanmvs/mvs/patch_match_options.h).
patch_match:
  backend: cpu                  # cpu (threads, the reference) | cuda (GPU)
  # Source views: the K temporal neighbours nearest in time with a usable baseline.
  num_sources: 4                # K, 1..8
  max_source_offset: 6          # sources among frames i-6 .. i+6
  min_baseline: 0.05            # metres; closer sources are skipped (a stopped car)
  # The stereo partner (the rig's second camera at the same instant) as one more source view where the
  # recording has one (KITTI: image_3 / image_03); commands then read it (dataset.load_right).
  stereo_source: true
  # Search range, metres (docs/PROTOCOL.md: 0.6-96 m, the widened KITTI range 1-80 m).
  min_depth: 0.6
  max_depth: 96.0
  # Schedule; each stage can be switched off for the paper's ablation.
  num_scales: 3                 # MS: pyramid levels (factor 2); 1 = single scale
  num_photo_iterations: 3       # N_photo per level
  num_planar_iterations: 3      # N_planar per level (ACMP planar priors); 0 = off
  num_geom_iterations: 2        # N_geom geometric passes per level; 0 = off
  geom_pass_iterations: 1       # red-black iterations within one geometric pass
  depth_normal_consistency: true  # GC: the depth-normal consistency term L_cons
  refine: true                  # Ref: the global refiner after every level
  # Matching cost: bilateral-weighted NCC, 11x11 window, stride 2.
  sigma_spatial: 5.0            # pixels
  sigma_color: 3.0              # intensity levels (0-255)
  # View selection (ACMH/ACMP).
  good_threshold: 0.8           # tau(t) = 0.8 exp(-t^2 / 90)
  bad_threshold: 1.2
  num_view_samples: 15          # Monte-Carlo draws per pixel
  perturbation: 0.02            # relative depth perturbation at t = 0 (halved every iteration)
  # Planar priors (ACMP).
  support_cost_threshold: 0.1   # support points need a cost below this
  support_cell_size: 5          # one support point per 5x5 cell
  prior_sigma_angle_deg: 5.0    # sigma_a; sigma_d = (max_depth - min_depth) / 64
  # Geometric consistency (ACMM) and depth-normal consistency (the paper).
  lambda_rep: 0.1               # weight of L_rep
  tau: 2.0                      # pixels: L_rep = min(reprojection error, tau)
  lambda_cons: 0.1              # weight of L_cons
  # Multi-scale (ACMM).
  upsample_sigma_spatial: 0.5   # joint bilateral upsampling, coarse pixels
  upsample_sigma_range: 25.5    # intensity levels (0-255)
  upsample_radius: 2            # coarse pixels
  detail_margin: 0.1            # detail restorer: a fine hypothesis must lower the cost by this much
  # The road plane as one more hypothesis of every pixel update: ground_height metres below the camera,
  # normal = the camera's up axis made orthogonal to the direction of travel; it wins only where it fits
  # the images better. 0 = off (a camera of unknown mounting height).
  ground_height: 0.0
  ground_floor_tolerance: 0.0   # metres below the ground plane where surfaces may still lie; 0 = no floor
  # Seeds (any seed provider): Gaussian perturbation of seeded hypotheses.
  seed_depth_noise: 0.02        # relative depth sigma
  seed_normal_noise_deg: 3.0    # degrees
  seed_prior_sigma: 0.05        # seeded pixels keep a soft prior (relative depth width) at every level;
                                # 0 = seeds only initialize the coarsest level (the paper)
  seed_prior_weight: 4.0        # weight of the seed prior against the photometric cost (planar prior: 1)
  # What the result keeps of its seeds: at the end the seed planes stay, and between them a pixel keeps
  # PatchMatch's depth only where its cost is below seed_fallback_cost and at least seed_fallback_views
  # source views agree with it (fusion's check); elsewhere it takes the seeds' own depth (their Delaunay
  # interpolation; stereo: its depth, holes filled). seed_fallback_cost 0 = off (the paper).
  seed_fallback_cost: 0.2
  seed_fallback_views: 2
  # Execution.
  random_seed: 0                # counter-based random numbers: same seed, same result
  num_threads: 0                # CPU threads; 0 = all cores
  gpu_streams: 4                # CUDA: frames processed concurrently
  cuda_exact_arithmetic: false  # CUDA: bit-identical to the CPU reference (3x slower; tests, debugging)

# refine::RefinerOptions (sdk/refine/include/urbanmvs/refine/refiner_options.h): the global refiner run after
# every pyramid level when patch_match.refine is on. Inside PatchMatch it runs where PatchMatch runs (the
# commands set its backend to patch_match.backend); the key matters for the refiner used on its own.
refine:
  backend: cpu
  # E = (1/N) sum c_i |rho_i - rho_hat_i| + (lambda/N) [sum_i ||(w_ij r_ij)_j|| + gamma sum_ij w_ij ||g_i - g_j||]
  lambda: 7.5                # weight of the graph regulariser
  gamma: 5.5                 # weight of the plane-gradient differences
  window_size: 9             # pixels, neighbour search window
  patch_size: 3              # pixels, patch compared between two pixels
  max_neighbors: 20          # strongest edges kept per pixel
  sigma_intensity: 0.07      # patch similarity, intensities in [0, 1]
  sigma_spatial: 3.0         # pixels
  min_relative_weight: 0.0001  # edges below this weight (strongest: 1) are dropped
  num_iterations: 60         # primal-dual iterations per level
  step_first: 1.0            # primal step multiplier at the first iteration (geometric decay) ...
  step_last: 0.002           # ... and at the last
  gradient_step_scale: 0.01  # step scale of the plane gradient relative to the inverse depth
  num_threads: 0             # CPU threads; 0 = all cores
  report_energy: false       # evaluate the energy before and after (costs a pass)

# Seed providers (sensors/README.md documents every provider's section, seeds.<name>:).
seeds:
  provider: none             # none | keypoints | tracked_keypoints | lidar | stereo

# fusion::FusionOptions (sdk/fusion/include/urbanmvs/fusion/fusion_options.h).
fusion:
  max_reprojection: 2.0      # gamma, pixels
  max_relative_depth: 0.01   # epsilon
  max_normal_angle_deg: 10.0 # theta, degrees
  min_views: 2               # N_min
  window_radius: 3           # sources i-3 .. i+3; 2 * radius + 1 frames in memory
  min_depth: 0.0             # metres; depths outside [min_depth, max_depth] are ignored
  max_depth: 0.0             # 0 = no upper limit
  max_cost: 2.0              # pixels with a larger matching cost are ignored (2 keeps all)
  skip_corrupt_frames: false # true: warn and skip a corrupt frame; false: stop with an error naming it
  num_threads: 0

# map::TileMapOptions (sdk/map/include/urbanmvs/map/tile_map_options.h).
map:
  tile_size: 20.0            # metres (Autoware's map loader wants ~20 m)
  voxel_size: 0.1            # metres; tile_size must be a whole multiple
  memory_budget_mb: 512.0    # tiles beyond it are flushed to disk and merged back when revisited
  world_up: "-y"             # up axis of the world frame when not georeferenced: "-y" (camera convention) or z

# map_export::ExportOptions (sdk/export/include/urbanmvs/export/map_export.h).
export:
  pcd: true                  # binary PCD per tile (through PCL)
  ply: false                 # binary PLY per tile
  las: false                 # LAS 1.4, point format 7, per tile
  normals: true
  colors: true
  prefix: ""                 # prepended to the tile file names

# calib::LidarCameraOptions (calib/include/urbanmvs/calib/lidar_camera.h): `urbanmvs calib refine-lidar`
# and `urbanmvs calib check`, the photometric LiDAR-camera extrinsic.
calib:
  scan_step: 1               # every scan_step-th scan, >= 1
  max_scans: 16              # at most this many scans, spread over the sequence
  neighbor_frames: 2         # frames before and after a scan's frame compared with it (0: stereo only)
  stereo: true               # also compare with the scan's own frame's stereo partner, if loaded
  points_per_scan: 1500
  grid_cell: 4               # pixels (full resolution): at most one point per cell
  min_depth: 3.0             # metres
  max_depth: 35.0            # metres; far points have too little parallax
  min_gradient: 6.0          # grey levels per pixel: least texture at a point
  texture_window: 4.0        # pixels: Gaussian window of the texture measure
  border: 4                  # pixels from the image border ignored
  normal_radius: 6           # pixels: scan neighbours of the local plane
  normal_distance: 0.15      # fraction of the depth: neighbours kept for the plane
  min_view_cosine: 0.05      # planes seen more edge-on are dropped
  occlusion_radius: 3        # pixels
  occlusion_tolerance: 0.2   # fraction of the depth a nearer point must be to hide one
  image_level: 1             # images halved this many times (0 = full resolution), [0, 4]
  num_scales: 3              # blur scales solved coarse to fine, [1, 6]
  blur_sigma: 0.5            # pixels: blur of the finest scale (doubles per scale)
  patch_spacing: 1.5         # pixels: grid step of the 3 x 3 patch
  loss_scale: 30.0           # grey levels: Huber scale of a patch residual
  max_iterations: 50         # Levenberg-Marquardt iterations per scale
  final_passes: 4            # solves of the finest scale, points re-picked at each, [1, 10]
  num_threads: 0             # <= 0: all cores
