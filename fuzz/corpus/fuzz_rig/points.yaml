p0_left_corner: 2556
p1_upper_lip_top: 402
p2_lower_lip_bottom: 1041
