# Termination-connector socket of the Task Board (Sec. 4.3, Figs. 14, 15), for the spiral and
# combined (spiral + registration) searches that slide the plug over the surface.
# As in the paper, the map is drawn for the plug's centre treated as a point: the heights
# are those the plug's face rests at when its centre is over a cell, and the goal is the set
# of centre positions from which the plug drops into the socket (the socket radius less the
# plug radius plus the 2 mm insertion tolerance, here a 2 mm radius). Dimensions other than
# the tolerance are not published and were chosen to resemble Fig. 14.
name: taskboard_connector
description: >-
  Assumed dimensions (mm): housing plate 32 x 32 at 3; collar ring 11 to 16 across at 4.5
  (the plug rests on it and fails to engage); entry recess 11 across at 1.5 (the plug
  glides over it); label plate 10 x 5 at 6; goal 4 across, the plug seated 4 below the board.
resolution: 0.0001
size: [0.04, 0.04]
goal: socket
base_name: board
height_tolerance: 0.001
regions:
  - name: housing
    height: 0.003
    shape: {rect: {min: [0.004, 0.004], max: [0.036, 0.036]}}
  - name: label
    height: 0.006
    shape: {rect: {min: [0.024, 0.028], max: [0.034, 0.033]}}
  - name: collar
    height: 0.0045
    shape: {ring: {center: [0.02, 0.02], inner: 0.0055, outer: 0.008}}
  - name: recess
    height: 0.0015
    shape: {circle: {center: [0.02, 0.02], radius: 0.0055}}
  - name: socket
    height: -0.004
    shape: {circle: {center: [0.02, 0.02], radius: 0.002}}
