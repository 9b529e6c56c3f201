# Hand-drawn boxes [x0, y0, x1, y1] for the 28 photos of hagrid_samples.jpg (a collage:
# each entry's `region` is its photo's rectangle in the collage, found from the white
# lines between them; its boxes are in the photo's own pixels, drawn by eye on a 25 px
# grid before any photo was shown to the detector). `faces`: forehead to chin;
# `hands`: every clearly visible hand (two hands pressed together, one box); `ignore`:
# hands cut by the photo's edge or behind the body, and a second person too far back
# to label (a detection there is neither a hit nor a false hand). `split`: all
# `tuning` (may be looked at to choose parameters): the set was added for tuning,
# above all for hands hanging at the side, which the tuning halves of ../hagrid and
# ../people show few of. Nothing here is reported as held-out.
r0c0:
  what: woman in a dress standing by a wardrobe, one hand raised, the other hanging
  image: hagrid_samples.jpg
  region: [7, 6, 736, 417]
  split: tuning
  faces:
    - [370, 35, 420, 95]
  hands:
    - [433, 145, 472, 205]
    - [315, 285, 350, 340]
  ignore: []
r0c1:
  what: young man close, index finger pointed at the camera
  image: hagrid_samples.jpg
  region: [741, 6, 1046, 417]
  split: tuning
  faces:
    - [115, 12, 180, 105]
  hands:
    - [95, 160, 150, 235]
  ignore: []
r0c2:
  what: man standing far back in a doorway, both hands at his chest
  image: hagrid_samples.jpg
  region: [1050, 6, 1278, 417]
  split: tuning
  faces:
    - [85, 35, 110, 70]
  hands:
    - [85, 70, 120, 102]
  ignore: []
r0c3:
  what: woman framing her face with both hands, from below
  image: hagrid_samples.jpg
  region: [1282, 6, 1588, 417]
  split: tuning
  faces:
    - [110, 85, 180, 170]
  hands:
    - [160, 180, 240, 235]
    - [100, 215, 175, 295]
  ignore: []
r0c4:
  what: boy close, an L sign by his face
  image: hagrid_samples.jpg
  region: [1592, 6, 1898, 417]
  split: tuning
  faces:
    - [45, 90, 130, 215]
  hands:
    - [120, 100, 215, 210]
  ignore: []
r0c5:
  what: woman standing close, three fingers up, the other arm hanging out of the frame
  image: hagrid_samples.jpg
  region: [1902, 6, 2130, 417]
  split: tuning
  faces:
    - [60, 55, 125, 140]
  hands:
    - [135, 95, 190, 190]
  ignore:
    - [0, 300, 30, 350]
r0c6:
  what: man seated, both hands up in L signs at his chest
  image: hagrid_samples.jpg
  region: [2134, 6, 2440, 417]
  split: tuning
  faces:
    - [140, 140, 195, 215]
  hands:
    - [105, 230, 160, 300]
    - [190, 230, 250, 300]
  ignore: []
r1c0:
  what: girl seated at a table, one hand raised, the other on the table at the edge
  image: hagrid_samples.jpg
  region: [7, 419, 333, 856]
  split: tuning
  faces:
    - [115, 190, 170, 260]
  hands:
    - [190, 225, 245, 285]
  ignore:
    - [0, 385, 60, 437]
r1c1:
  what: woman in a face mask seated at a desk, one hand raised, one on the desk
  image: hagrid_samples.jpg
  region: [337, 419, 663, 856]
  split: tuning
  faces:
    - [140, 135, 200, 210]
  hands:
    - [65, 170, 115, 235]
    - [200, 390, 250, 430]
  ignore: []
r1c2:
  what: man standing, index finger pointed at the camera, the other arm hanging
  image: hagrid_samples.jpg
  region: [668, 419, 994, 856]
  split: tuning
  faces:
    - [140, 65, 195, 145]
  hands:
    - [105, 200, 155, 265]
  ignore:
    - [230, 380, 270, 437]
r1c3:
  what: man standing, a heart with both hands at his chest
  image: hagrid_samples.jpg
  region: [999, 419, 1325, 856]
  split: tuning
  faces:
    - [140, 70, 200, 150]
  hands:
    - [135, 190, 180, 240]
    - [170, 190, 215, 240]
  ignore: []
r1c4:
  what: man in glasses seated in a kitchen, palms together at his chin
  image: hagrid_samples.jpg
  region: [1329, 419, 2109, 856]
  split: tuning
  faces:
    - [330, 55, 430, 165]
  hands:
    - [345, 160, 425, 320]
  ignore: []
r1c5:
  what: woman seen from below against a bright lamp, one finger up
  image: hagrid_samples.jpg
  region: [2113, 419, 2440, 856]
  split: tuning
  faces:
    - [125, 195, 170, 250]
  hands:
    - [170, 235, 205, 300]
  ignore:
    - [45, 400, 80, 437]
r2c0:
  what: woman with curly hair standing far back, one finger up
  image: hagrid_samples.jpg
  region: [7, 860, 296, 1247]
  split: tuning
  faces:
    - [125, 258, 162, 305]
  hands:
    - [105, 268, 132, 322]
  ignore: []
r2c1:
  what: woman lying back, close, a fist by her face
  image: hagrid_samples.jpg
  region: [300, 860, 589, 1247]
  split: tuning
  faces:
    - [125, 55, 250, 230]
  hands:
    - [0, 125, 95, 225]
  ignore: []
r2c2:
  what: bearded man standing far back, hand at his ear, the other hanging
  image: hagrid_samples.jpg
  region: [593, 860, 877, 1247]
  split: tuning
  faces:
    - [105, 120, 140, 175]
  hands:
    - [140, 140, 172, 180]
    - [55, 300, 78, 332]
  ignore: []
r2c3:
  what: man in a uniform shirt, one finger up
  image: hagrid_samples.jpg
  region: [883, 860, 1573, 1247]
  split: tuning
  faces:
    - [278, 185, 350, 268]
  hands:
    - [430, 180, 490, 250]
  ignore: []
r2c4:
  what: girl standing, a hand raised, the other behind her back
  image: hagrid_samples.jpg
  region: [1577, 860, 1851, 1247]
  split: tuning
  faces:
    - [105, 140, 140, 185]
  hands:
    - [165, 145, 190, 175]
  ignore:
    - [68, 245, 95, 275]
r2c5:
  what: woman seated on the floor, four fingers up
  image: hagrid_samples.jpg
  region: [1856, 860, 2145, 1247]
  split: tuning
  faces:
    - [95, 90, 150, 160]
  hands:
    - [190, 120, 240, 205]
  ignore: []
r2c6:
  what: man in camouflage, hands crossed at his chest, a second man behind
  image: hagrid_samples.jpg
  region: [2149, 860, 2440, 1247]
  split: tuning
  faces:
    - [115, 40, 168, 108]
  hands:
    - [85, 110, 150, 160]
    - [130, 150, 185, 195]
  ignore:
    - [210, 85, 255, 150]
r3c0:
  what: man close in a dim room, a thumb down by his face
  image: hagrid_samples.jpg
  region: [7, 1250, 452, 1626]
  split: tuning
  faces:
    - [205, 110, 335, 295]
  hands:
    - [110, 135, 215, 285]
  ignore: []
r3c1:
  what: man standing, a heart with both hands at his chest
  image: hagrid_samples.jpg
  region: [456, 1250, 737, 1626]
  split: tuning
  faces:
    - [105, 65, 160, 135]
  hands:
    - [95, 165, 135, 215]
    - [135, 165, 175, 215]
  ignore: []
r3c2:
  what: man in a green-lit room, palms together at his chest
  image: hagrid_samples.jpg
  region: [741, 1250, 987, 1626]
  split: tuning
  faces:
    - [85, 105, 135, 175]
  hands:
    - [95, 170, 130, 240]
  ignore: []
r3c3:
  what: man in overalls, both hands up in L signs
  image: hagrid_samples.jpg
  region: [991, 1250, 1207, 1626]
  split: tuning
  faces:
    - [85, 95, 130, 150]
  hands:
    - [30, 115, 75, 165]
    - [130, 130, 170, 180]
  ignore: []
r3c4:
  what: man standing, a heart with both hands at his chest
  image: hagrid_samples.jpg
  region: [1211, 1250, 1491, 1626]
  split: tuning
  faces:
    - [130, 180, 170, 235]
  hands:
    - [110, 250, 150, 285]
    - [150, 250, 185, 285]
  ignore: []
r3c5:
  what: man in scrubs, a hand across his chest, the other hanging
  image: hagrid_samples.jpg
  region: [1496, 1250, 1776, 1626]
  split: tuning
  faces:
    - [105, 130, 142, 178]
  hands:
    - [115, 180, 170, 220]
    - [62, 322, 92, 368]
  ignore: []
r3c6:
  what: woman in a headwrap, backlit, a thumb up
  image: hagrid_samples.jpg
  region: [1780, 1250, 2155, 1626]
  split: tuning
  faces:
    - [105, 35, 178, 118]
  hands:
    - [190, 190, 240, 290]
  ignore: []
r3c7:
  what: woman backlit by a window, a thumb up, the other arm hanging out of the frame
  image: hagrid_samples.jpg
  region: [2159, 1250, 2440, 1626]
  split: tuning
  faces:
    - [115, 50, 175, 125]
  hands:
    - [55, 165, 95, 235]
  ignore:
    - [220, 330, 255, 376]
