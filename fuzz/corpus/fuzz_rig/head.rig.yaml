# kouxing face rig (docs/formats.md). Positions in metres, glTF space.
kouxing_rig: 2
source: "kouxing deriveRig: landmarks from the geometry (muscle/landmarks.cpp); muscles from Waters (1987) scaled to the mouth width, with the speech muscles Waters lacks placed by anatomy (muscle/rig.cpp)"
skin_vertices: 4262
mouth_width_m: 0.043
landmarks:
  p0_left_corner: 2607
  p1_upper_lip_top: 402
  p2_lower_lip_bottom: 1079
  p3_centre: [0, -0.065399945, 0.089999996]
  p4_right_corner: 451
contours:
  upper_inner: [2607, 2623, 2597, 2596, 3888, 2703, 2701, 2700, 2702, 2706, 554, 553, 549, 548, 547, 550, 1810, 439, 438, 466, 451]
  lower_inner: [2607, 2606, 3602, 3603, 3627, 2618, 2616, 2697, 2698, 2719, 2699, 678, 546, 568, 544, 545, 458, 460, 1534, 1510, 1509, 448, 451]
  upper_outer: [2607, 3692, 3690, 2647, 2585, 402, 427, 490, 1602, 1604, 451]
  lower_outer: [2607, 2582, 2693, 3177, 2690, 1079, 537, 751, 538, 424, 451]
lip_tags:
  upper: [388, 389, 390, 391, 398, 399, 400, 401, 402, 403, 425, 426, 427, 429, 430, 431, 432, 433, 434, 435, 436, 437, 438, 439, 440, 441, 462, 463, 464, 465, 466, 476, 477, 478, 479, 480, 481, 482, 483, 484, 485, 486, 487, 488, 491, 492, 493, 494, 495, 496, 497, 498, 499, 500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, 512, 513, 514, 515, 516, 517, 518, 519, 520, 521, 522, 547, 548, 549, 550, 553, 554, 557, 558, 561, 562, 567, 569, 570, 571, 572, 573, 574, 576, 577, 590, 591, 592, 593, 595, 596, 608, 609, 610, 611, 613, 614, 1805, 1806, 1807, 1808, 1809, 1810, 1811, 1812, 1813, 1814, 2549, 2550, 2551, 2552, 2559, 2560, 2561, 2583, 2584, 2585, 2587, 2588, 2589, 2590, 2591, 2592, 2593, 2594, 2595, 2596, 2597, 2598, 2599, 2620, 2621, 2622, 2623, 2624, 2634, 2635, 2636, 2637, 2638, 2639, 2640, 2641, 2642, 2643, 2644, 2645, 2646, 2647, 2650, 2651, 2652, 2653, 2654, 2655, 2656, 2657, 2658, 2659, 2660, 2661, 2662, 2663, 2664, 2665, 2666, 2667, 2668, 2669, 2670, 2671, 2672, 2673, 2674, 2675, 2700, 2701, 2702, 2703, 2706, 2711, 2712, 2717, 2718, 2720, 2721, 2722, 2723, 2724, 2726, 2727, 2740, 2741, 2742, 2744, 2745, 2757, 2758, 2759, 2761, 2762, 3883, 3884, 3885, 3886, 3887, 3888, 3889, 3890, 3891, 3892]
  lower: [392, 393, 394, 395, 396, 442, 443, 444, 445, 446, 447, 448, 449, 450, 452, 453, 454, 455, 456, 457, 458, 459, 460, 461, 467, 470, 471, 472, 473, 474, 475, 523, 524, 525, 526, 527, 528, 529, 530, 531, 532, 533, 534, 535, 536, 537, 538, 541, 542, 543, 544, 545, 546, 551, 552, 555, 556, 559, 560, 564, 565, 566, 568, 575, 580, 582, 584, 594, 598, 600, 601, 612, 657, 660, 664, 669, 678, 684, 689, 698, 701, 711, 714, 1079, 1504, 1505, 1506, 1507, 1508, 1509, 1510, 1511, 1532, 1533, 1534, 1535, 1536, 1537, 1538, 1539, 2553, 2554, 2555, 2556, 2557, 2600, 2601, 2602, 2603, 2604, 2605, 2606, 2608, 2609, 2610, 2611, 2612, 2613, 2614, 2615, 2616, 2617, 2618, 2619, 2625, 2627, 2628, 2630, 2631, 2632, 2633, 2676, 2677, 2678, 2679, 2680, 2681, 2682, 2683, 2684, 2685, 2686, 2687, 2688, 2689, 2690, 2693, 2694, 2695, 2696, 2697, 2698, 2699, 2704, 2705, 2707, 2708, 2709, 2710, 2714, 2715, 2716, 2719, 2725, 2730, 2732, 2734, 2743, 2747, 2749, 2751, 2760, 3597, 3598, 3599, 3600, 3601, 3602, 3603, 3604, 3625, 3626, 3627, 3628, 3629, 3630, 3631, 3632]
jaw:
  left_pivot: [0.055624496, -0.022011198, 0.0109]
  right_pivot: [-0.055624496, -0.022011198, 0.0109]
muscles:
  - {name: zygomatic_major_l, head_vertex: 2607, head: [0.0215, -0.06594992, 0.0818], tail: [0.052106686, -0.023648325, 0.065092996], zone_deg: 45, falloff_start_m: 0.05207974, falloff_end_m: 0.07417078, contraction_w: 0.14}
  - {name: depressor_anguli_l, head_vertex: 2622, head: [0.0207, -0.06531848, 0.084199995], tail: [0.03504363, -0.09410533, 0.045181528], zone_deg: 65, falloff_start_m: 0.048037164, falloff_end_m: 0.069915436, contraction_w: 0.14}
  - {name: risorius_l, head_vertex: 2607, head: [0.0215, -0.06594992, 0.0818], tail: [0.057105094, -0.06389578, 0.05578089], zone_deg: 30, falloff_start_m: 0.04193942, falloff_end_m: 0.06564676, contraction_w: 0.079447985}
  - {name: buccinator_l, head_vertex: 2607, head: [0.0215, -0.06594992, 0.0818], tail: [0.040671974, -0.06594992, 0.03797834], zone_deg: 35, falloff_start_m: 0.04544042, falloff_end_m: 0.06718202, contraction_w: 0.14}
  - {name: levator_labii_l, head_vertex: 2723, head: [0.0064, -0.060063366, 0.0852], tail: [0.011379937, -0.03281942, 0.07904458], zone_deg: 35, falloff_start_m: 0.026952583, falloff_end_m: 0.04342114, contraction_w: 0.258922}
  - {name: depressor_labii_l, head_vertex: 2689, head: [0.0061, -0.07333512, 0.0933], tail: [0.011242994, -0.09256452, 0.08315286], zone_deg: 40, falloff_start_m: 0.021225322, falloff_end_m: 0.037392445, contraction_w: 0.14}
  - {name: zygomatic_major_r, head_vertex: 451, head: [-0.0215, -0.06594992, 0.0818], tail: [-0.052106686, -0.023648325, 0.065092996], zone_deg: 45, falloff_start_m: 0.05207974, falloff_end_m: 0.07417078, contraction_w: 0.14}
  - {name: depressor_anguli_r, head_vertex: 464, head: [-0.0207, -0.06531848, 0.084199995], tail: [-0.03504363, -0.09410533, 0.045181528], zone_deg: 65, falloff_start_m: 0.048037164, falloff_end_m: 0.069915436, contraction_w: 0.14}
  - {name: risorius_r, head_vertex: 451, head: [-0.0215, -0.06594992, 0.0818], tail: [-0.057105094, -0.06389578, 0.05578089], zone_deg: 30, falloff_start_m: 0.04193942, falloff_end_m: 0.06564676, contraction_w: 0.079447985}
  - {name: buccinator_r, head_vertex: 451, head: [-0.0215, -0.06594992, 0.0818], tail: [-0.040671974, -0.06594992, 0.03797834], zone_deg: 35, falloff_start_m: 0.04544042, falloff_end_m: 0.06718202, contraction_w: 0.14}
  - {name: levator_labii_r, head_vertex: 573, head: [-0.0064, -0.060063366, 0.0852], tail: [-0.011379937, -0.03281942, 0.07904458], zone_deg: 35, falloff_start_m: 0.026952583, falloff_end_m: 0.04342114, contraction_w: 0.258922}
  - {name: depressor_labii_r, head_vertex: 536, head: [-0.0061, -0.07333512, 0.0933], tail: [-0.011242994, -0.09256452, 0.08315286], zone_deg: 40, falloff_start_m: 0.021225322, falloff_end_m: 0.037392445, contraction_w: 0.14}
  - {name: mentalis, head_vertex: 1080, head: [0, -0.08305001, 0.0862], tail: [0, -0.07522273, 0.07657516], zone_deg: 40, falloff_start_m: 0.01178551, falloff_end_m: 0.0296058, contraction_w: 0.14}
sphincter: {centre: [0, -0.065399945, 0.08499999], semi_axis_x_m: 0.0344, semi_axis_y_m: 0.021752669, depth_m: 0.012900001}
# maxima at control value 1: angles in radians, lengths as fractions of the mouth width
# (muscle/rig.h); kouxing rig --calibrate fits them to measured lips (calibration below)
amplitudes:
  jaw_rad: 0.22704986
  close_upper_rad: 0.15
  close_upper_shift_w: 0.015923567
  close_lower_rad: 0.15
  close_lower_shift_w: 0.015923567
  adduct_lower_rad: 0.6824209
  adduct_lower_shift_w: 0.05
  adduct_upper_rad: 0.25
  adduct_upper_shift_w: 0.019108279
  protrude_rad: 0.2
  protrude_contraction_w: 0.054140124
  protrude_shift_w: 0.13693234
  tilt_rad: 0.35
  radial_contraction_w: 0.08644262
  muscle_contraction_w: 0.14
  press_depth_w: 0.020000134
  tongue_tip_rise_w: 0.22
  tongue_back_rise_w: 0.18
  tongue_forward_w: 0.25
# how far the weights reach: each ramp [where its weight is 0, where it is 1]. The jaw carries
# a vertex by three: across the slit (mouth widths W along the mouth's vertical from P3), ahead
# of the jaw joints (metres along +Z from the pivots) and above the throat (W along +Y from P2);
# the lips' region (Zhou & Wang 2008 eq. 2) is the lip ellipse scaled by reach, to depth_m behind
regions:
  jaw: {across_slit_w: [0.15, -0.15], ahead_of_pivots_m: [-0.01, 0.03], above_throat_w: [-1.6, -1]}
  lips: {reach: 1.3, depth_m: 0.015}
# measured on the posed mesh after calibration, as fractions of the rest mouth width W0;
# range [lo, hi] (.nan: open), target: the fitted value or the middle of the range
calibration:
  source: "kouxing rig --calibrate against lip_targets.yaml with visemes.yaml at 2 syllables/s"
  residuals:
    - {name: "rest width", measured: 1, target: 1, range: [0.999, 1.001]}
    - {name: "rest aperture", measured: 0, target: -0.01, range: [-0.02, 0]}
    - {name: "rest protrusion", measured: 0, target: 0, range: [-0.001, 0.001]}
    - {name: "rest largest_gap_mm", measured: 0.011375427, target: 0.5, range: [.nan, 0.5]}
    - {name: "A width", measured: 1, target: 1.015, range: [0.95, 1.08]}
    - {name: "A aperture", measured: 0.29957744, target: 0.2, range: [0.2, .nan]}
    - {name: "A protrusion", measured: 0, target: 0.04, range: [.nan, 0.04]}
    - {name: "A jaw", measured: 0.31999975, target: 0.32, range: [0.23, 0.42], fitted: jaw_rad}
    - {name: "O width", measured: 0.8438254, target: 0.88, range: [.nan, 0.88]}
    - {name: "O aperture", measured: 0.17437409, target: 0.13, range: [0.06, 0.2]}
    - {name: "O protrusion", measured: 0.097500026, target: 0.09, range: [0.09, .nan]}
    - {name: "E width", measured: 1, target: 1, range: [0.95, 1.05]}
    - {name: "E aperture", measured: 0.14392929, target: 0.14, range: [0.08, 0.2]}
    - {name: "E protrusion", measured: 0, target: 0.04, range: [.nan, 0.04]}
    - {name: "I width", measured: 1.1, target: 1.1, range: [1.06, .nan], fitted: risorius}
    - {name: "I aperture", measured: 0.07634887, target: 0.074999996, range: [0.03, 0.12]}
    - {name: "I protrusion", measured: -0.00590987, target: 0.02, range: [.nan, 0.02]}
    - {name: "I jaw", measured: 0.0733463, target: 0.093, range: [.nan, 0.093]}
    - {name: "U width", measured: 0.72, target: 0.72, range: [.nan, 0.8], fitted: radial_contraction_w}
    - {name: "U aperture", measured: 0.07234046, target: 0.065, range: [0.03, 0.1]}
    - {name: "U protrusion", measured: 0.15000011, target: 0.15, range: [0.12, .nan], fitted: protrude_shift_w}
    - {name: "U round_ratio", measured: 2.3014235, target: 3, range: [.nan, 3]}
    - {name: "UE width", measured: 0.7760001, target: 0.84, range: [.nan, 0.84]}
    - {name: "UE aperture", measured: 0.062248215, target: 0.065, range: [0.03, 0.1]}
    - {name: "UE protrusion", measured: 0.12000009, target: 0.1, range: [0.1, .nan]}
    - {name: "BPM aperture", measured: -0.020000303, target: -0.02, range: [.nan, -0.01], fitted: press_depth_w}
    - {name: "BPM largest_gap_mm", measured: 0, target: 0.5, range: [.nan, 0.5]}
    - {name: "F width", measured: 0.989584, target: 1, range: [0.95, 1.05]}
    - {name: "F aperture", measured: 0.049999893, target: 0.05, range: [0.02, 0.08], fitted: levator_labii}
    - {name: "F protrusion_lower", measured: -0.10525054, target: 0, range: [.nan, 0]}
    - {name: "F lip_teeth_mm", measured: 1.1000004, target: 1.1, range: [.nan, 1.5], fitted: adduct_lower_rad}
    - {name: "ZHCHSH width", measured: 0.9293854, target: 0.95, range: [.nan, 0.95]}
    - {name: "ZHCHSH aperture", measured: 0.059129715, target: 0.05, range: [0.05, .nan]}
    - {name: "ZHCHSH protrusion_gain", measured: 0.056956567, target: 0.04, range: [0.04, .nan]}
    - {name: "R width", measured: 0.92350155, target: 0.95, range: [.nan, 0.95]}
    - {name: "R aperture", measured: 0.062467918, target: 0.05, range: [0.05, .nan]}
    - {name: "R protrusion_gain", measured: 0.051300716, target: 0.04, range: [0.04, .nan]}
    - {name: "ZCS jaw", measured: 0.026848428, target: 0.093, range: [.nan, 0.093]}
    - {name: "JQX jaw", measured: 0.021683414, target: 0.093, range: [.nan, 0.093]}
