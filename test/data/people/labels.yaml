# Hand-drawn boxes [x0, y0, x1, y1] (pixels of each image at its own size), drawn by
# eye on a 25-50 px grid for issue 9's evaluation set of people the project was never
# tuned on. `hands`: every clearly visible hand (gloved too); `ignore`: hands cut by the
# image edge, hidden in a pocket or half behind the body, and people too far behind to
# label (a detection there is neither a hit nor a false hand). `split`: `tuning` photos
# may be looked at to choose parameters; `held-out` ones only to report.
three_people.jpg:
  what: three men indoors, two standing (one waving with a raised arm), one seated
  split: held-out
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
  split: held-out
  faces:
    - [455, 250, 515, 310]
  hands:
    - [243, 290, 300, 318]
    - [698, 298, 755, 325]
  ignore: []
seated_street.jpg:
  what: a woman seated on the ground outdoors, hands resting on her knees, laughing
  split: held-out
  faces:
    - [295, 45, 390, 150]
  hands:
    - [215, 335, 285, 445]
    - [560, 300, 625, 420]
  ignore: []
boy_doughnut.jpg:
  what: a boy outdoors holding a doughnut up in both hands, close, smiling
  split: tuning
  faces:
    - [178, 60, 338, 212]
  hands:
    - [268, 195, 400, 350]
    - [370, 210, 435, 320]
  ignore: []
frisbee.jpg:
  what: a woman on a lawn throwing a frisbee, one arm stretched out level, face in profile
  split: tuning
  faces:
    - [215, 150, 258, 192]
  hands:
    - [130, 224, 153, 246]
    - [327, 236, 363, 254]
  ignore: []
multi_skiing.jpg:
  what: a woman and a child on a ski slope, gloved hands on ski poles, goggles, skiers behind
  split: tuning
  faces:
    - [132, 68, 200, 130]
    - [252, 150, 328, 222]
  hands:
    - [155, 280, 195, 322]
    - [180, 300, 212, 335]
    - [400, 300, 453, 350]
    - [330, 210, 377, 280]
  ignore:
    - [355, 155, 395, 255]    # skiers far behind
    - [460, 135, 512, 265]
soccer.png:
  what: three footballers, two faces in profile or small, arms out and hanging
  split: tuning
  faces:
    - [150, 62, 198, 128]
    - [290, 28, 333, 72]
  hands:
    - [80, 228, 108, 260]
    - [265, 158, 290, 180]
    - [322, 132, 350, 156]
    - [400, 232, 430, 260]
  ignore:
    - [222, 198, 238, 222]    # half hidden behind the body
tennis_standing.jpg:
  what: a woman standing close, laughing, one hand open at the waist, the other on a racket
  split: tuning
  faces:
    - [192, 30, 300, 168]
  hands:
    - [240, 387, 350, 448]
    - [75, 442, 138, 500]
  ignore: []
two_on_bench.jpg:
  what: two women seated on a park bench looking down at a baby, small in the picture
  split: tuning
  faces:
    - [332, 235, 366, 274]
    - [390, 240, 425, 278]
  hands:
    - [305, 330, 326, 350]
    - [385, 320, 410, 340]
  ignore: []
fire_hydrant.jpg:
  what: a woman crouching, hugging a fire hydrant, both hands on it, sunglasses
  split: held-out
  faces:
    - [200, 68, 300, 165]
  hands:
    - [255, 200, 350, 252]
    - [340, 240, 420, 295]
  ignore: []
looking_at_computer.jpg:
  what: a man seated at a laptop looking down, one hand at his chest
  split: held-out
  faces:
    - [200, 185, 278, 272]
  hands:
    - [155, 300, 205, 380]
  ignore: []
on_bus.jpg:
  what: a woman seated on a bus with a phone at her ear, a man in sunglasses behind
  split: held-out
  faces:
    - [315, 35, 405, 125]
    - [5, 90, 58, 165]
  hands:
    - [328, 105, 390, 200]
    - [207, 330, 240, 370]
  ignore: []
tennis.jpg:
  what: a woman hitting a tennis ball, both arms stretched out to the racket, face in profile
  split: held-out
  faces:
    - [118, 65, 183, 132]
  hands:
    - [335, 122, 378, 158]
    - [330, 148, 368, 190]
  ignore: []
tie_with_beer.jpg:
  what: a man in a suit standing, holding a bottle at his waist, people far behind
  split: held-out
  faces:
    - [195, 70, 322, 220]
  hands:
    - [262, 450, 368, 512]
  ignore:
    - [0, 180, 55, 260]       # people seated far behind
    - [478, 290, 513, 513]    # someone cut by the right edge
with_computer.jpg:
  what: a woman indoors, in glasses, holding up a small laptop, someone behind
  split: held-out
  faces:
    - [178, 30, 312, 235]
  hands:
    - [75, 385, 125, 480]
  ignore:
    - [350, 485, 390, 513]    # cut by the bottom edge
    - [0, 150, 115, 370]      # someone behind, back turned
