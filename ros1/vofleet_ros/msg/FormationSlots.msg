# A formation's slots, from its leader's controller on <leader>/formation_slots at every tick.
# The leader chooses the formation's shape from the state of the tick (the scenario's
# formations[].shapes and reshape, as `vofleet run` does); each follower takes its slot from
# here. Sent at every tick, not only when the shape changes, so that a follower knows the
# slots of the tick it plans.

Header header                   # stamp: the tick; frame_id: the fleet frame the leader plans in
uint32 shape                    # the current shape: its index in the formation's shapes
string shape_kind               # its kind (v, line, column, wedge, diamond, offsets)
bool reshaped                   # the shape changed at this tick
float64 corridor_width_m        # the free corridor the leader measured (m)
string[] followers              # the followers' names, in the formation's order
geometry_msgs/Point[] slots     # each one's slot in the leader's frame: x forwards, y to its left (m)
