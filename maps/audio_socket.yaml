# Audio socket of Sec. 4.1 (Figs. 2, 3, 7): a 3.5 mm jack socket in a round housing on a table.
# The search area is 4 x 4 cm at 0.1 mm (400 x 400 cells); the housing is 20 mm across and
# 10 mm high, the socket hole 3.5 mm across with its floor 5 mm above the table.
name: audio_socket
resolution: 0.0001        # metres per cell
size: [0.04, 0.04]        # map extent in x, y (metres)
goal: hole                # name of the target region
base_name: table          # name of the base plane (height 0) where no shape covers a cell
height_tolerance: 0.001   # two faces closer than this are one region
regions:                  # painted in order; a later shape overwrites earlier cells
  - name: housing
    height: 0.010         # metres above the base plane
    shape: {circle: {center: [0.02, 0.02], radius: 0.010}}
  - name: hole
    height: 0.005
    shape: {circle: {center: [0.02, 0.02], radius: 0.00175}}
