# Paper Fig. 2: the planar 2-link arm (unit links, x-z plane) whose end effector follows a
# vertical line from bottom to top; the manipulability ellipses along it and the TOV radius a(s),
# the ellipse's radius along the direction of motion. Units: m, degrees where a key says _deg.
name: fig2_planar_line
description: "2-link arm, end effector on a vertical line (x = 1.2, z from -0.6 to 0.6)"

robot:
  model: ../models/planar_2link.xml
  tcp_site: tcp
  flange_site: ""        # a bare arm: no flange
  # Elbow up (q2 > 0) at the start (1.2, -0.6): the closed-form IK gives q = (-74.4, 95.7) deg.
  seed_q_deg: [-74.4, 95.7]

object:
  size: [0.02, 0.02, 0.02]           # a point-like object held at the end effector
  pose: [1.2, 0.0, -0.6, 1, 0, 0, 0]

path:
  type: screw
  translation: [0.0, 0.0, 1.2]       # straight up

grasp: [0, 0, 0, 1, 0, 0, 0]         # the end effector at the object

tov:
  samples: 41
  task: planar_xz                    # position in the arm's plane only
