# Rough terrain, held out: the bundled rough-terrain scenario (0.2 m/s, pile of 1-2 cm mats up
# to 0.11 m, Kalman estimator) on 200 terrain seeds that no setting was ever chosen on. Session 7
# measured 182 of 200 (91 %; per set of 20: 18, 17, 20, 18, 19, 19, 17, 18, 18, 18), and 163
# without heading_follow and course_hold (docs/controller.md "Terrain"). About 2.5 min on 2 cores.
#   hzdhlip eval data/sweeps/rough_terrain_heldout.yaml --jobs 2
scenario: ../scenarios/rough_terrain.yaml
repeats: 1
# As in rough_terrain.yaml: no fall, and the torso on the pile beyond its first metre.
success_region: {x: [2.0, 6.0], y: [-0.8, 0.8]}
axes:
  - {name: seed, key: seed, values: [800, 801, 802, 803, 804, 805, 806, 807, 808, 809,
                                     810, 811, 812, 813, 814, 815, 816, 817, 818, 819,
                                     820, 821, 822, 823, 824, 825, 826, 827, 828, 829,
                                     830, 831, 832, 833, 834, 835, 836, 837, 838, 839,
                                     840, 841, 842, 843, 844, 845, 846, 847, 848, 849,
                                     850, 851, 852, 853, 854, 855, 856, 857, 858, 859,
                                     860, 861, 862, 863, 864, 865, 866, 867, 868, 869,
                                     870, 871, 872, 873, 874, 875, 876, 877, 878, 879,
                                     880, 881, 882, 883, 884, 885, 886, 887, 888, 889,
                                     890, 891, 892, 893, 894, 895, 896, 897, 898, 899,
                                     900, 901, 902, 903, 904, 905, 906, 907, 908, 909,
                                     910, 911, 912, 913, 914, 915, 916, 917, 918, 919,
                                     920, 921, 922, 923, 924, 925, 926, 927, 928, 929,
                                     930, 931, 932, 933, 934, 935, 936, 937, 938, 939,
                                     940, 941, 942, 943, 944, 945, 946, 947, 948, 949,
                                     950, 951, 952, 953, 954, 955, 956, 957, 958, 959,
                                     960, 961, 962, 963, 964, 965, 966, 967, 968, 969,
                                     970, 971, 972, 973, 974, 975, 976, 977, 978, 979,
                                     980, 981, 982, 983, 984, 985, 986, 987, 988, 989,
                                     990, 991, 992, 993, 994, 995, 996, 997, 998, 999]}
