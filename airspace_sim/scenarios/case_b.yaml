# Case B: unseen evaluation sector (from the D2MAV-A plugins). Two parallel
# opposite routes crossed by a north-south route: 3 routes, 2 intersections
# near 90 degrees, 110-115 nm each.
name: case_b
description: Unseen case. 3 routes, 2 intersections near 90 deg, 110-115 nm each.
routes:
  - name: r0
    start: {lat_deg: 41.0144, lon_deg: -92.5640}
    exit:  {lat_deg: 41.0144, lon_deg: -95.0246}
  - name: r1
    start: {lat_deg: 41.5920, lon_deg: -95.0246}
    exit:  {lat_deg: 41.5920, lon_deg: -92.5640}
  - name: r2
    start: {lat_deg: 42.2628, lon_deg: -93.79429}
    exit:  {lat_deg: 40.3548, lon_deg: -93.79429}
