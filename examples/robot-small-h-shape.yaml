# signnav deploy --config examples/robot-small-h-shape.yaml --goal "Go to room 10" --robot sim
# The built-in small-h-shape building anchored to the world at 1 m a cell; see docs/robot.md.
format: signnav-robot/1
map: small-h-shape              # a built-in environment, a signnav-map/1 file or a nav2 map.yaml
frame:                          # where the grid lies in the map frame (ROS map_server convention)
  resolution: 1.0               # metres a cell
  origin: [0.0, 0.0]            # x, y of the grid's lower-left corner, metres
  heading_deg: 0.0              # direction of the grid's column axis (+x), degrees
calibration:                    # the robot stands here, facing this way, when deploy starts
  cell: [5, 3]                  # row, col (row 0 at the top); must be a free cell
  facing: right                 # up, down, left, right, or a yaw in degrees (map frame)
policy:
  method: signnav               # any registered method (docs/methods.md lists them)
  llm: rules                    # any reasoner (rules, openai, llamacpp)
  sensor: window                # or cone:fov=120:range=15
  perception: truth             # the map's text; ocr: the robot's cameras read (spot, ros2)
limits:
  max_step_m: 1.5               # refuse a waypoint farther than this from the robot
  relocalise_m: 0.75            # a pose farther than this from every free cell is "lost"
  move_timeout_s: 30            # per waypoint
  timeout_s: 1800               # the whole deployment
  max_failed_moves: 5           # in a row, then stop
# log: FILE                    # JSON lines, relative to this file; without it deploy
                                # appends to deploy-MAP.jsonl where it runs (--log overrides)
robot:
  sim:                          # --robot sim: a kinematic robot with seeded faults
    seed: 0
    speed_mps: 0.5
    odom_start: [3.0, -2.0, 30.0]   # its odometry pose at the start: x, y, yaw (degrees)
    drift_m: 0.005              # odometry random walk, metres per sqrt(metre)
    yaw_drift_deg: 0.02         # degrees per sqrt(metre)
    noise_m: 0.05               # where a move settles around its goal (std)
    fail: 0.05                  # probability a move fails outright
    partial: 0.05               # probability a move stops part way
  spot:                         # --robot spot (pip install 'signnav[spot]')
    hostname: 192.168.80.3      # else $SPOT_HOSTNAME
    username_env: BOSDYN_CLIENT_USERNAME   # credentials come from these variables only
    password_env: BOSDYN_CLIENT_PASSWORD
    max_speed_mps: 0.5
  ros2:                         # --robot ros2 (pip install 'signnav[ros]'), via rosbridge_server
    host: localhost
    port: 9090
    action: /navigate_to_pose
    pose_source: amcl           # amcl (/amcl_pose) or tf (/tf, map -> base_link)
    cameras: []                 # for --perception ocr, e.g. [{image: /camera/image_raw,
                                #   info: /camera/camera_info, depth: /camera/depth/image_raw,
                                #   mount: [0.3, 0.0, 0.0], height_m: 1.0}]
