seed: 7
reflex: {k_in: 12, d_near: 0.05}
grid: {step: 0.025, x_range: [-0.05, 0], y_range: [0, 0.05], controllers: "full"}
#--set
model.scene="models/scenes/shelf.xml"
sim.wire_codecs=true
