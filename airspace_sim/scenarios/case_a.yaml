# Case A: the training sector (Brittain & Wei, D2MAV-A). Two routes of
# 224.6 nm near Des Moines crossing once at 17.7 degrees.
name: case_a
description: Training case. 2 routes, 1 intersection, 17.7 deg crossing, 224.6 nm each.
routes:
  - name: r0
    start: {lat_deg: 41.0144, lon_deg: -95.0246}
    exit:  {lat_deg: 41.5919, lon_deg: -90.1034}
  - name: r1
    start: {lat_deg: 41.5919, lon_deg: -95.0246}
    exit:  {lat_deg: 41.0144, lon_deg: -90.1034}
