# Probe socket housing of the euRobin Task Board (Sec. 4.2, Figs. 12, 13): the probe is
# stowed along the robot's x axis, so the map normal (map z) points along robot x and R0 is
# the paper's permutation matrix. The paper gives a 400 x 400 depth map at 0.1 mm and a 4 mm
# hole; the other dimensions are not published and were chosen here to look like the
# housing in Fig. 12: a rectangular body with a raised side rib, a round boss around the
# socket with a chamfer ring, and a recessed label plate.
name: taskboard_probe
description: >-
  Assumed dimensions (mm): body 30 x 24 at 8 high; side rib 9 x 24 at 11; boss 12 across
  at 14; chamfer ring 4 to 6 across at 12; label recess 7 x 4 at 6; hole 4 across with
  its floor at 4.
resolution: 0.0001
size: [0.04, 0.04]
goal: hole
base_name: board
height_tolerance: 0.001
rotation:                 # R0 = base_from_map: map x -> robot y, map y -> robot z, map z -> robot x
  - [0, 0, 1]
  - [1, 0, 0]
  - [0, 1, 0]
regions:
  - name: body
    height: 0.008
    shape: {rect: {min: [0.005, 0.008], max: [0.035, 0.032]}}
  - name: rib
    height: 0.011
    shape: {rect: {min: [0.005, 0.008], max: [0.014, 0.032]}}
  - name: label
    height: 0.006
    shape: {rect: {min: [0.026, 0.010], max: [0.033, 0.014]}}
  - name: boss
    height: 0.014
    shape: {circle: {center: [0.022, 0.021], radius: 0.006}}
  - name: chamfer
    height: 0.012
    shape: {ring: {center: [0.022, 0.021], inner: 0.002, outer: 0.003}}
  - name: hole
    height: 0.004
    shape: {circle: {center: [0.022, 0.021], radius: 0.002}}
