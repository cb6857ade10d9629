# A Virtuose-6D-like master (Haption Virtuose 6D35-45, the device of the paper's experiments).
# Haption's product sheet for the 6D35-45 gives (as widely quoted; check your unit's manual):
# a translational workspace of about 45 cm (a cube of ~0.45 m side around the central pose),
# rotations of roughly +-35..+-60 deg, a peak force of 35 N and continuous force of ~10 N,
# peak torque ~3 N m and continuous ~1 N m. The cue saturates at the continuous values.
# Handle mass and inertia: the apparent mass at the handle of such a cable-driven arm is of the
# order of 1 kg (gravity pre-compensated, paper eq. 17); inertia of a ~15 cm handle of that mass.
# A device file describes one device completely: every key is required.
mass: 1.0                 # kg, effective translational mass at the handle
inertia: 0.004            # kg m^2, effective rotational inertia (isotropic: no Coriolis term)
damping_translation: 8.0  # N s/m, B_m of eq. (19): the controller's damping
damping_rotation: 0.05    # N m s/rad
workspace_half_extent: [0.225, 0.225, 0.225]  # m: a 45 cm cube around the central pose
workspace_angle_deg: 60   # largest handle rotation from the central pose
max_force: 10.0           # N, continuous force: cue saturation
max_torque: 1.0           # N m, continuous torque
force_channels: 3         # renders force along all three axes
torque_channels: 3        # and torque about all three
coupling:                 # the workspace scale (eq. 18): slave twist per handle twist
  translation: 1.0
  rotation: 1.0
