# A 3D Systems Touch (formerly Phantom Omni / Geomagic Touch): 6-DoF sensing, 3-DoF force output.
# 3D Systems' specification sheet gives a usable workspace of about 160 W x 120 H x 70 D mm, a peak
# force of 3.3 N and a continuous force of 0.88 N, and no torque output (check your unit's manual).
# Here W is the master frame's y, H its z and D its x. The Touch cannot make the 25 cm reach at unit
# scale: use the clutch (indexing), or raise the coupling.
mass: 0.045               # kg, apparent mass at the stylus tip (of the order of the sheet's 45 g)
inertia: 0.0001           # kg m^2, the stylus about its gimbal
damping_translation: 2.0  # N s/m, a controller damping the device renders stably
damping_rotation: 0.005   # N m s/rad
workspace_half_extent: [0.035, 0.08, 0.06]  # m: 70 D x 160 W x 120 H mm
workspace_angle_deg: 60   # gimbal range, roughly
max_force: 0.88           # N, continuous force: cue saturation
max_torque: 0.0           # N m: no torque output
force_channels: 3         # renders force along all three axes
torque_channels: 0        # none: the cue's torque is dropped, and reported
coupling:                 # the workspace scale (eq. 18): slave twist per handle twist
  translation: 1.0
  rotation: 1.0
