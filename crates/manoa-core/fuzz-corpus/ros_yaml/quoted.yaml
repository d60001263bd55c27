image: "grey.png"  # the image
resolution: 0.5
mode: trinary
negate: 1
