image: grey.png
resolution: 1
origin: [1, 2]
