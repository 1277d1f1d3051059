# Two links, block style, no parameters: the smallest valid spec (parse-level fixture only; with
# two wheels it is not a principally kinematic system).
model: two_link
links:
  - name: head
    length: 0.2
    wheel:
      position: 0.05
  - name: tail
    length: 1/10
    wheel: {}
joints:
  - name: r1
body_frame:
  link: head
