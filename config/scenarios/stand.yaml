name: stand
duration: 5.0
gait: stand
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
metrics:
  window: [1.0, 5.0]
