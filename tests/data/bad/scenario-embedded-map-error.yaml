# expect: 2: map.bounds: box is empty or inverted
map: {bounds: {min: [0, 0], max: [-100, 100]}}
