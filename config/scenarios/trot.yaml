name: trot
duration: 10.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
metrics:
  window: [3.0, 10.0]
