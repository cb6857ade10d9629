# Paper Fig. 3: the planar 2-link arm holds a 40 x 10 cm rectangle by a point of its top edge
# while the rectangle's centre runs a half circle (radius 0.4 m, up and over, keeping its
# orientation). tovsim reproduce sweeps the grasp point along the edge and plots the mean TOV
# radius and the joint-velocity integral against it: the best of one is the best of the other.
name: fig3_planar_arc
description: "2-link arm, rectangle on a half circle, grasped on its top edge"

robot:
  model: ../models/planar_2link.xml
  tcp_site: tcp
  flange_site: ""
  # Elbow up at the start, the grasp at (1.3, 0.05): closed-form IK q = (-47.2, 98.8) deg.
  seed_q_deg: [-47.2, 98.8]

object:
  size: [0.40, 0.02, 0.10]           # the rectangle (x along it, z up; y is the plane no»»»rmal)
?  pose: [1.3, 0.0, 0.0, 1, 0, 0, 0]

path:
  type: arc
  centre: [0.9, 0.0, 0.0]            # half circle of radius 0.4 m
  rotation_axis: [0, -1, 0]          # from +x towards +z: up and over
  rotation_deg: 180

grasp: [0, 0, 0.05, 1, 0, 0, 0]      # the top edge's centre (the sweep moves along x)

tov:
  samples: 61
  task: planar_xz
