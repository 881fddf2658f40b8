# A maze, 600 x 600 units: an 8 x 8 grid of cells of pitch 75, walls 10 thick (outer walls 5),
# so every corridor is 65 wide. A perfect maze (randomised depth-first search, Python
# random.Random(2021), generated once and committed as data) with an open 2 x 2-cell room at
# the centre that holds a U-shaped (concave) polygon; the room adds a few loops.
name: maze
bounds: {min: [0, 0], max: [600, 600]}
obstacles:
  # Outer walls.
  - rect: {min: [0, 0], max: [600, 5]}
  - rect: {min: [0, 595], max: [600, 600]}
  - rect: {min: [0, 0], max: [5, 600]}
  - rect: {min: [595, 0], max: [600, 600]}
  # Walls along x (merged runs).
  - rect: {min: [70, 70], max: [230, 80]}
  - rect: {min: [370, 70], max: [455, 80]}
  - rect: {min: [295, 145], max: [380, 155]}
  - rect: {min: [445, 145], max: [530, 155]}
  - rect: {min: [0, 220], max: [155, 230]}
  - rect: {min: [220, 220], max: [305, 230]}
  - rect: {min: [370, 220], max: [455, 230]}
  - rect: {min: [70, 295], max: [155, 305]}
  - rect: {min: [370, 295], max: [455, 305]}
  - rect: {min: [0, 370], max: [80, 380]}
  - rect: {min: [145, 370], max: [230, 380]}
  - rect: {min: [370, 370], max: [530, 380]}
  - rect: {min: [70, 445], max: [155, 455]}
  - rect: {min: [220, 445], max: [305, 455]}
  - rect: {min: [445, 445], max: [600, 455]}
  - rect: {min: [70, 520], max: [230, 530]}
  - rect: {min: [295, 520], max: [455, 530]}
  # Walls along y (merged runs).
  - rect: {min: [70, 0], max: [80, 155]}
  - rect: {min: [145, 145], max: [155, 455]}
  - rect: {min: [220, 70], max: [230, 305]}
  - rect: {min: [220, 445], max: [230, 530]}
  - rect: {min: [295, 70], max: [305, 155]}
  - rect: {min: [295, 370], max: [305, 455]}
  - rect: {min: [295, 520], max: [305, 600]}
  - rect: {min: [370, 145], max: [380, 230]}
  - rect: {min: [370, 370], max: [380, 530]}
  - rect: {min: [445, 70], max: [455, 155]}
  - rect: {min: [445, 220], max: [455, 305]}
  - rect: {min: [520, 0], max: [530, 80]}
  - rect: {min: [520, 145], max: [530, 380]}
  - rect: {min: [520, 445], max: [530, 530]}
  # The centre room's U-shaped sculpture, open to the north (slot 40 wide, 65 deep).
  - polygon: [[255, 255], [345, 255], [345, 345], [320, 345], [320, 280], [280, 280], [280, 345],
              [255, 345]]
