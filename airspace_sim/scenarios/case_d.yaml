# Case D: unseen evaluation sector, our reconstruction (the paper shows it
# only in a missing figure): case C plus a fourth route from the south-west,
# 4 routes and 5 intersections.
name: case_d
description: Unseen case (reconstruction). Case C plus r3; 4 routes, 5 intersections.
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
  - name: r3
    start: {lat_deg: 40.0, lon_deg: -94.0}
    exit:  {lat_deg: 43.0, lon_deg: -95.0246}
