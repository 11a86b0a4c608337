# One completed touch of a LocateHole goal, published on ~/touches.

# Stamp of the contact (or of the end of the descent when nothing was hit); frame_id is the
# robot base frame.
std_msgs/Header header
# Touch number within the goal, 1 for the first (the feedback's `touch` after it).
uint32 index
# Robot frame: the point the probe descended towards (metres).
geometry_msgs/Point target
# Robot frame: where the probe stopped: the contact point, or the end of the descent (metres).
geometry_msgs/Point contact
# Whether the force along the normal exceeded force_threshold during the descent.
bool contact_found
# Index of the map region matched by the contact height, -1 when none matched.
int32 region
# Name of that region ("" when none).
string region_name
# Peak force along the map normal during the touch (N).
float64 force_n
# Area of the search region S_s after this touch was taken into account (m^2).
float64 candidate_area
# Search phase the touch belonged to: height_estimation | registration | spiral | moving.
string phase
