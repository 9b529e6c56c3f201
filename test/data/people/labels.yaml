# Hand-drawn boxes [x0, y0, x1, y1] (pixels of each image at its own size), drawn by
# eye on a 25-50 px grid for issue 9's evaluation set of people the project was never
# tuned on. `hands`: every clearly visible hand; `ignore`: hands cut by the image edge
# or hidden in a pocket (a detection there is neither a hit nor a false hand).
three_people.jpg:
  what: three men indoors, two standing (one waving with a raised arm), one seated
  faces:
    - [110, 40, 265, 220]
    - [310, 330, 490, 570]
    - [805, 40, 955, 240]
  hands:
    - [540, 0, 645, 110]      # the raised, waving hand
    - [745, 665, 805, 750]    # hanging at the hip
  ignore:
    - [0, 630, 40, 780]       # cut by the left edge
    - [980, 640, 1049, 725]   # in a pocket
arms_out_beach.jpg:
  what: a man standing on a beach, both arms stretched out sideways, face in profile
  faces:
    - [455, 250, 515, 310]
  hands:
    - [243, 290, 300, 318]
    - [698, 298, 755, 325]
  ignore: []
seated_street.jpg:
  what: a woman seated on the ground outdoors, hands resting on her knees, laughing
  faces:
    - [295, 45, 390, 150]
  hands:
    - [215, 335, 285, 445]
    - [560, 300, 625, 420]
  ignore: []
