object:
  kind: apple
  offset: [0.025, -0.0125]
#--set
controller.kind=full
rates.controller_hz=1000
arm.kp=[100, 100, 50, 50, 20, 20, 10]
