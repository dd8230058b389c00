audio:
  master_volume: 0.3
window:
  width: 800
audio:
  crowd_volume: 0.2
  master_volume: 0.9
