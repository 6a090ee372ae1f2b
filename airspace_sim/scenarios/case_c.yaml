# Case C: unseen evaluation sector. 3 routes, 3 intersections (about 38, 77
# and 115 degrees). r2's heading is the true bearing start -> exit (the
# original plugin's spawn heading for it was wrong).
name: case_c
description: Unseen case. 3 routes, 3 intersections (about 38, 77, 115 deg).
routes:
  - name: r0
    start: {lat_deg: 40.5144, lon_deg: -95.0246}
    exit:  {lat_deg: 42.5919, lon_deg: -90.1034}
  - name: r1
    start: {lat_deg: 41.5919, lon_deg: -95.0246}
    exit:  {lat_deg: 41.0144, lon_deg: -90.1034}
  - name: r2
    start: {lat_deg: 40.0, lon_deg: -90.5}
    exit:  {lat_deg: 43.0, lon_deg: -91.8}
