# An office floor, 800 x 500 units, for robots of radius 5 (the paper's scale: 1 unit ~ 1 cm).
# Walls are 10 thick, doors 50-60 wide. A corridor (y 220..280) runs the whole width; four rooms
# open on it from the north (A, B, C, D; A and B also share a door) and three from the south
# (E, F, G; F and G also share a door). Furniture: shelves, desks, a round meeting table, an
# L-shaped reception counter (concave polygon), server racks and a plant.
#
#   y=500 +--------+--------+--------+--------+
#         |   A    =   B    |   C    |   D    |      = door between rooms
#         +--  ----+---  ---+---  ---+---  ---+ y=280
#         |               corridor            |
#         +-----  -+-----  -+----  ----  -----+ y=220
#         |   E     |   F   =       G         |
#   y=0   +---------+-------+-----------------+
#         x=0      250     500               800
name: office
bounds: {min: [0, 0], max: [800, 500]}
obstacles:
  # Outer walls.
  - rect: {min: [0, 0], max: [800, 10]}
  - rect: {min: [0, 490], max: [800, 500]}
  - rect: {min: [0, 0], max: [10, 500]}
  - rect: {min: [790, 0], max: [800, 500]}
  # North corridor wall (y 280..290); doors at x 80-130, 270-320, 470-520, 660-710.
  - rect: {min: [10, 280], max: [80, 290]}
  - rect: {min: [130, 280], max: [270, 290]}
  - rect: {min: [320, 280], max: [470, 290]}
  - rect: {min: [520, 280], max: [660, 290]}
  - rect: {min: [710, 280], max: [790, 290]}
  # North room partitions; A-B door at y 380-430.
  - rect: {min: [195, 290], max: [205, 380]}
  - rect: {min: [195, 430], max: [205, 490]}
  - rect: {min: [395, 290], max: [405, 490]}
  - rect: {min: [595, 290], max: [605, 490]}
  # South corridor wall (y 210..220); doors at x 150-200, 330-390, 560-610, 700-750.
  - rect: {min: [10, 210], max: [150, 220]}
  - rect: {min: [200, 210], max: [330, 220]}
  - rect: {min: [390, 210], max: [560, 220]}
  - rect: {min: [610, 210], max: [700, 220]}
  - rect: {min: [750, 210], max: [790, 220]}
  # South room partitions; F-G door at y 80-130.
  - rect: {min: [245, 10], max: [255, 210]}
  - rect: {min: [495, 10], max: [505, 80]}
  - rect: {min: [495, 130], max: [505, 210]}
  # Room A: a bookshelf.
  - rect: {min: [30, 430], max: [150, 460]}
  # Room B: two desks.
  - rect: {min: [240, 330], max: [360, 370]}
  - rect: {min: [240, 410], max: [360, 450]}
  # Room C: the round meeting table.
  - circle: {center: [500, 390], radius: 45}
  # Room D: a sofa and a plant.
  - rect: {min: [720, 330], max: [770, 400]}
  - circle: {center: [640, 455], radius: 15}
  # Room E: the L-shaped reception counter.
  - polygon: [[40, 40], [140, 40], [140, 70], [70, 70], [70, 150], [40, 150]]
  # Room F: three server racks.
  - rect: {min: [290, 40], max: [310, 160]}
  - rect: {min: [350, 40], max: [370, 160]}
  - rect: {min: [410, 40], max: [430, 160]}
  # Room G: open-plan desks.
  - rect: {min: [540, 40], max: [620, 80]}
  - rect: {min: [660, 40], max: [740, 80]}
  - rect: {min: [540, 120], max: [620, 160]}
  - rect: {min: [660, 120], max: [740, 160]}
