image: grey.png
resolution: 1e-300
