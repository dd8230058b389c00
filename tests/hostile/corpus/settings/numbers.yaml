audio:
  master_volume: .inf
  crowd_volume: .nan
window:
  width: 99999999999999999999
  height: 600
