# Titan: the biggest keeper there is, and he can be bigger still.
format: 1
name: Titan
description: Huge and slow. Grows to fill the goal for a few seconds.
colours:
  shirt: "#8e2b2b"
  shorts: "#1c1c1c"
  gloves: "#f1c40f"
body:
  height: 2.04
  reach: 0.95
stats:
  speed: 3.6
  dive: 4.6
  reaction: 0.26
power:
  name: Colossus
  description: Grows to 1.3 times his size for 3 seconds.
  effects:
    - type: grow
      scale: 1.3
      duration: 3.0
  limit:
    uses: 2
video: videos/titan.mp4
flag: textures/flag_titan.png
a0: &a0 {x: 1, y: 2}
a1: &a1 {p: *a0, q: *a0, r: *a0}
a2: &a2 {p: *a1, q: *a1, r: *a1}
a3: &a3 {p: *a2, q: *a2, r: *a2}
a4: &a4 {p: *a3, q: *a3, r: *a3}
a5: &a5 {p: *a4, q: *a4, r: *a4}
a6: &a6 {p: *a5, q: *a5, r: *a5}
a7: &a7 {p: *a6, q: *a6, r: *a6}
a8: &a8 {p: *a7, q: *a7, r: *a7}
a9: &a9 {p: *a8, q: *a8, r: *a8}
a10: &a10 {p: *a9, q: *a9, r: *a9}
a11: &a11 {p: *a10, q: *a10, r: *a10}
a12: &a12 {p: *a11, q: *a11, r: *a11}
a13: &a13 {p: *a12, q: *a12, r: *a12}
a14: &a14 {p: *a13, q: *a13, r: *a13}
a15: &a15 {p: *a14, q: *a14, r: *a14}
a16: &a16 {p: *a15, q: *a15, r: *a15}
a17: &a17 {p: *a16, q: *a16, r: *a16}
a18: &a18 {p: *a17, q: *a17, r: *a17}
a19: &a19 {p: *a18, q: *a18, r: *a18}
a20: &a20 {p: *a19, q: *a19, r: *a19}
a21: &a21 {p: *a20, q: *a20, r: *a20}
a22: &a22 {p: *a21, q: *a21, r: *a21}
a23: &a23 {p: *a22, q: *a22, r: *a22}
a24: &a24 {p: *a23, q: *a23, r: *a23}
a25: &a25 {p: *a24, q: *a24, r: *a24}
a26: &a26 {p: *a25, q: *a25, r: *a25}
a27: &a27 {p: *a26, q: *a26, r: *a26}
a28: &a28 {p: *a27, q: *a27, r: *a27}
a29: &a29 {p: *a28, q: *a28, r: *a28}
