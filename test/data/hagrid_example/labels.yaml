# Hand-drawn boxes [x0, y0, x1, y1] for 44 of the 50 photos of example.jpeg (a collage
# of 128x128 photos, 10 across and 5 down with no lines between them: each entry's
# `region` is its photo's square, r<row>c<column>; its boxes are in the photo's own
# pixels, drawn by eye on the photo enlarged 6x with an 8 px grid, before any photo was
# shown to the detector). `faces`: forehead to chin; `hands`: every clearly visible
# hand; `ignore`: hands cut by the photo's edge, behind the body or too dim to tell (a
# detection there is neither a hit nor a false hand). Six photos have no face to place
# by (below, at the end, as comments) and are left out. `split`: all `held-out`: the
# set was added on 2026-12-25 to report the defaults on people nothing was tuned or
# judged on; it is never to be used to choose or judge a parameter (README beside it).
r0c0:
  what: woman in a dress standing far back in a corridor, a phone call at her chin
  image: example.jpeg
  region: [0, 0, 128, 128]
  split: held-out
  faces:
    - [53, 1, 68, 17]
  hands:
    - [55, 14, 67, 27]
  ignore: []
r0c1:
  what: young man in a yellow vest close, an OK sign by his face
  image: example.jpeg
  region: [128, 0, 256, 128]
  split: held-out
  faces:
    - [50, 21, 74, 54]
  hands:
    - [23, 37, 45, 69]
  ignore: []
r0c2:
  what: woman in a blue jumper, index finger up, the other hand hanging
  image: example.jpeg
  region: [256, 0, 384, 128]
  split: held-out
  faces:
    - [54, 21, 71, 48]
  hands:
    - [15, 31, 28, 52]
    - [78, 90, 92, 108]
  ignore: []
r0c3:
  what: young woman in an apron in a kitchen, palm up, the other hand hanging cut
  image: example.jpeg
  region: [384, 0, 512, 128]
  split: held-out
  faces:
    - [48, 15, 67, 42]
  hands:
    - [79, 31, 99, 58]
  ignore:
    - [22, 106, 36, 128]
r0c4:
  what: woman standing far back in a shop, a hand raised at her shoulder
  image: example.jpeg
  region: [512, 0, 640, 128]
  split: held-out
  faces:
    - [67, 11, 78, 23]
  hands: []
  ignore:
    - [58, 18, 67, 33]
r0c7:
  what: man in an orange shirt taking a mirror photo, phone in one hand, the other raised
  image: example.jpeg
  region: [896, 0, 1024, 128]
  split: held-out
  faces:
    - [51, 0, 71, 28]
  hands:
    - [80, 2, 97, 29]
    - [50, 32, 72, 56]
  ignore: []
r0c8:
  what: young man in a blue top, a thumb up at his chest, the other hand on his head
  image: example.jpeg
  region: [1024, 0, 1152, 128]
  split: held-out
  faces:
    - [60, 21, 83, 55]
  hands:
    - [49, 54, 63, 78]
  ignore:
    - [78, 20, 96, 40]
r1c0:
  what: girl in a white vest, a palm raised, the other hand behind her
  image: example.jpeg
  region: [0, 128, 128, 256]
  split: held-out
  faces:
    - [62, 13, 81, 39]
  hands:
    - [31, 17, 49, 42]
  ignore:
    - [87, 68, 101, 92]
r1c1:
  what: woman in a pale T-shirt, four fingers raised at her shoulder
  image: example.jpeg
  region: [128, 128, 256, 256]
  split: held-out
  faces:
    - [64, 39, 88, 72]
  hands:
    - [103, 62, 127, 94]
  ignore: []
r1c2:
  what: man in a cap taking a mirror photo, the phone over half his face, a V sign
  image: example.jpeg
  region: [256, 128, 384, 256]
  split: held-out
  faces:
    - [88, 15, 117, 45]
  hands:
    - [60, 13, 75, 40]
    - [79, 37, 102, 60]
  ignore: []
r1c3:
  what: man far back in a workshop, a hand raised by his face
  image: example.jpeg
  region: [384, 128, 512, 256]
  split: held-out
  faces:
    - [79, 79, 91, 95]
  hands:
    - [64, 79, 75, 96]
  ignore: []
r1c4:
  what: woman in a garden, a hand at her chest, the other hanging at her side
  image: example.jpeg
  region: [512, 128, 640, 256]
  split: held-out
  faces:
    - [41, 14, 57, 39]
  hands:
    - [44, 52, 58, 67]
    - [69, 91, 80, 106]
  ignore: []
r1c6:
  what: man in a dark top in a dim room, a hand raised beside him
  image: example.jpeg
  region: [768, 128, 896, 256]
  split: held-out
  faces:
    - [61, 84, 73, 101]
  hands:
    - [82, 91, 94, 109]
  ignore: []
r1c7:
  what: young man in a green T-shirt, one arm held out to the side
  image: example.jpeg
  region: [896, 128, 1024, 256]
  split: held-out
  faces:
    - [53, 84, 67, 103]
  hands:
    - [75, 98, 87, 112]
  ignore:
    - [57, 97, 66, 112]
r1c8:
  what: bearded man very close by a window, a flat hand raised by his face
  image: example.jpeg
  region: [1024, 128, 1152, 256]
  split: held-out
  faces:
    - [31, 22, 76, 84]
  hands:
    - [86, 28, 123, 96]
  ignore: []
r1c9:
  what: young man in a patterned T-shirt, a V sign raised, under a ceiling lamp
  image: example.jpeg
  region: [1152, 128, 1280, 256]
  split: held-out
  faces:
    - [63, 43, 80, 66]
  hands:
    - [36, 51, 51, 69]
  ignore:
    - [94, 104, 108, 128]
r2c0:
  what: man in a dark jacket by a pink wall, a hand raised, the other at his side
  image: example.jpeg
  region: [0, 256, 128, 384]
  split: held-out
  faces:
    - [29, 37, 45, 56]
  hands:
    - [58, 41, 70, 58]
  ignore:
    - [13, 88, 27, 108]
r2c1:
  what: woman in a dark cardigan, three fingers raised
  image: example.jpeg
  region: [128, 256, 256, 384]
  split: held-out
  faces:
    - [62, 2, 87, 33]
  hands:
    - [15, 15, 36, 46]
  ignore: []
r2c3:
  what: young man with dreadlocks in a dim room, a finger at his lips
  image: example.jpeg
  region: [384, 256, 512, 384]
  split: held-out
  faces:
    - [45, 42, 82, 88]
  hands:
    - [61, 77, 79, 109]
  ignore: []
r2c4:
  what: person in blue in a washed-out room by a window, a V sign raised
  image: example.jpeg
  region: [512, 256, 640, 384]
  split: held-out
  faces:
    - [61, 70, 76, 90]
  hands:
    - [86, 69, 98, 87]
  ignore: []
r2c5:
  what: woman in a striped top seated close, a phone-call hand under her chin
  image: example.jpeg
  region: [640, 256, 768, 384]
  split: held-out
  faces:
    - [57, 29, 93, 69]
  hands:
    - [50, 54, 82, 82]
  ignore:
    - [65, 114, 85, 128]
r2c6:
  what: woman in a cactus-print top close, a hand raised by her cheek
  image: example.jpeg
  region: [768, 256, 896, 384]
  split: held-out
  faces:
    - [47, 9, 88, 58]
  hands:
    - [74, 35, 111, 77]
  ignore: []
r2c7:
  what: young man in a face mask and a hoodie, a phone-call hand at his ear
  image: example.jpeg
  region: [896, 256, 1024, 384]
  split: held-out
  faces:
    - [54, 39, 71, 63]
  hands:
    - [65, 50, 82, 69]
  ignore:
    - [31, 106, 45, 128]
r2c8:
  what: man in a dark jacket in a dim, hazy room, a hand at his face
  image: example.jpeg
  region: [1024, 256, 1152, 384]
  split: held-out
  faces:
    - [43, 43, 63, 71]
  hands:
    - [62, 46, 80, 72]
  ignore: []
r2c9:
  what: older man very close in a hall, a finger at his lips
  image: example.jpeg
  region: [1152, 256, 1280, 384]
  split: held-out
  faces:
    - [45, 11, 101, 84]
  hands:
    - [48, 52, 93, 128]
  ignore: []
r3c0:
  what: blonde woman seated on a bed, a palm raised, the other hand in her lap cut
  image: example.jpeg
  region: [0, 384, 128, 512]
  split: held-out
  faces:
    - [49, 28, 71, 57]
  hands:
    - [89, 23, 108, 57]
  ignore:
    - [21, 106, 37, 128]
r3c1:
  what: older woman in glasses close, a palm raised to the camera, washed out
  image: example.jpeg
  region: [128, 384, 256, 512]
  split: held-out
  faces:
    - [73, 27, 126, 81]
  hands:
    - [6, 75, 58, 128]
  ignore: []
r3c2:
  what: woman in an orange dress in a hazy room, a V sign raised, the other hand at her chest
  image: example.jpeg
  region: [256, 384, 384, 512]
  split: held-out
  faces:
    - [55, 30, 67, 48]
  hands:
    - [81, 36, 93, 54]
  ignore:
    - [61, 50, 82, 66]
r3c3:
  what: young man lying back close, fingers at his nose and chin
  image: example.jpeg
  region: [384, 384, 512, 512]
  split: held-out
  faces:
    - [35, 19, 95, 75]
  hands:
    - [55, 46, 105, 111]
  ignore: []
r3c4:
  what: man in a white T-shirt, two fingers held up beside his face
  image: example.jpeg
  region: [512, 384, 640, 512]
  split: held-out
  faces:
    - [39, 0, 73, 39]
  hands:
    - [87, 1, 111, 59]
  ignore: []
r3c5:
  what: woman in an orange top in a playroom, a hand raised by her face
  image: example.jpeg
  region: [640, 384, 768, 512]
  split: held-out
  faces:
    - [45, 57, 60, 79]
  hands:
    - [37, 71, 48, 86]
  ignore: []
r3c6:
  what: man in a white T-shirt, a palm raised, the other hand on his hip
  image: example.jpeg
  region: [768, 384, 896, 512]
  split: held-out
  faces:
    - [49, 12, 76, 43]
  hands:
    - [90, 14, 117, 41]
    - [31, 97, 46, 115]
  ignore: []
r3c7:
  what: woman in a checked shirt close, a fist raised by her head
  image: example.jpeg
  region: [896, 384, 1024, 512]
  split: held-out
  faces:
    - [55, 0, 87, 35]
  hands:
    - [16, 7, 39, 30]
  ignore: []
r3c8:
  what: man backlit by a curtained window, the horns raised, the other hand at his side
  image: example.jpeg
  region: [1024, 384, 1152, 512]
  split: held-out
  faces:
    - [62, 4, 79, 28]
  hands:
    - [91, 13, 105, 36]
  ignore:
    - [38, 88, 52, 108]
r3c9:
  what: man in glasses and a yellow top, a hand raised above his head
  image: example.jpeg
  region: [1152, 384, 1280, 512]
  split: held-out
  faces:
    - [51, 6, 73, 36]
  hands:
    - [72, 0, 89, 35]
  ignore:
    - [19, 107, 34, 128]
r4c0:
  what: woman in a grey and black top in a doorway, a raised hand cut by the edge
  image: example.jpeg
  region: [0, 512, 128, 640]
  split: held-out
  faces:
    - [63, 40, 89, 71]
  hands: []
  ignore:
    - [112, 44, 128, 73]
r4c1:
  what: young man seated on a chair by a window, a hand raised, the other on his knee
  image: example.jpeg
  region: [128, 512, 256, 640]
  split: held-out
  faces:
    - [47, 8, 65, 33]
  hands:
    - [66, 16, 81, 39]
    - [33, 69, 46, 86]
  ignore: []
r4c2:
  what: woman in a red dress in a bright kitchen, a hand raised by her face
  image: example.jpeg
  region: [256, 512, 384, 640]
  split: held-out
  faces:
    - [47, 41, 59, 57]
  hands:
    - [24, 41, 36, 57]
  ignore: []
r4c3:
  what: bald man seated by a wall, a phone-call hand at his cheek, the other in his lap cut
  image: example.jpeg
  region: [384, 512, 512, 640]
  split: held-out
  faces:
    - [67, 64, 94, 93]
  hands:
    - [75, 78, 106, 102]
  ignore:
    - [59, 108, 83, 128]
r4c4:
  what: man in a dark jacket, a thumb down at his chest
  image: example.jpeg
  region: [512, 512, 640, 640]
  split: held-out
  faces:
    - [43, 39, 69, 69]
  hands:
    - [69, 66, 95, 98]
  ignore: []
r4c5:
  what: older man in a grey T-shirt, a finger at his lips, the other hand at his side cut
  image: example.jpeg
  region: [640, 512, 768, 640]
  split: held-out
  faces:
    - [39, 7, 63, 39]
  hands:
    - [45, 26, 64, 60]
  ignore:
    - [14, 104, 31, 128]
r4c6:
  what: young man in glasses and a cap, a palm raised with a watch on the wrist
  image: example.jpeg
  region: [768, 512, 896, 640]
  split: held-out
  faces:
    - [39, 27, 61, 54]
  hands:
    - [68, 38, 87, 72]
  ignore: []
r4c8:
  what: young woman in a white T-shirt in a kitchen, three fingers raised, the face cut at the forehead
  image: example.jpeg
  region: [1024, 512, 1152, 640]
  split: held-out
  faces:
    - [63, 0, 89, 24]
  hands:
    - [21, 7, 46, 48]
  ignore:
    - [112, 60, 128, 110]
r4c9:
  what: blonde woman in a dark green dress, three fingers raised
  image: example.jpeg
  region: [1152, 512, 1280, 640]
  split: held-out
  faces:
    - [52, 31, 78, 63]
  hands:
    - [13, 50, 30, 85]
  ignore:
    - [85, 106, 101, 128]
# Left out, no face to place the photo by:
# r0c5: no face in the tile (cut at the top)
# r0c6: face cut in half by the tile's bottom edge
# r0c9: a seated person far back in a mirror, the face behind a phone
# r1c5: man in a garden, his face hidden by his raised arm
# r2c2: a mirror photo, the face behind the phone and cut by the tile's top
# r4c7: a backlit man, the face washed out and cut by the tile's top
