grid: {step: 0.00001, x_range: [-1, 1], y_range: [-1, 1]}
model:
  scene: "../models/scenes/table.xml"
object:
  kind: "../scenes/table"
#--set
model.scene="a\"b.xml"
clutter.kinds=banana
