# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: obj-dsk-vel-global-up
  trajectory: scenes/desk.yaml
  utterance: Could you get a move on? I need the desk for a call in a minute.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-dsk-vel-touch-slower
  trajectory: scenes/desk.yaml
  utterance: Just a touch slower, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-dsk-vel-screen-slower
  trajectory: scenes/desk.yaml
  utterance: Take it slower when you're by the screen.
  expect:
    outcome: change
    velocity:
      at:
        near: computer monitor
      factor: down
      unchanged: [1, 2, 3, 7, 12, 14]
- id: obj-dsk-vel-thirty-percent
  trajectory: scenes/desk.yaml
  utterance: Go thirty percent quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.35]
- id: obj-dsk-vel-lamp-faster
  trajectory: scenes/desk.yaml
  utterance: You can speed up over by the lamp, there's nothing there to knock.
  expect:
    outcome: change
    velocity:
      at:
        near: desk lamp
      factor: up
      unchanged: [1, 5, 6, 7, 8, 9, 10, 14]
- id: obj-dsk-frc-coffee-ring
  trajectory: scenes/desk.yaml
  utterance: There's a coffee ring here, you'll need to scrub harder than that.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-dsk-frc-glass-ease
  trajectory: scenes/desk.yaml
  utterance: Ease off the pressure near my water glass, it's wobbling.
  expect:
    outcome: change
    force:
      at:
        near: water glass
      factor: down
      unchanged: [3, 4, 5, 9, 10, 11, 12]
- id: obj-dsk-frc-heavy-handed
  trajectory: scenes/desk.yaml
  utterance: Way too heavy-handed, love.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-dsk-frc-keyboard-firmer
  trajectory: scenes/desk.yaml
  utterance: Press a bit firmer in front of the keyboard, it's sticky there.
  expect:
    outcome: change
    force:
      at:
        near: keyboard
      factor: up
      unchanged: [3, 7, 8, 12]
- id: obj-dsk-pos-glass-berth
  trajectory: scenes/desk.yaml
  utterance: Give the glass a wider berth, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at:
        near: water glass
      away_from: water glass
- id: obj-dsk-pos-under-monitor
  trajectory: scenes/desk.yaml
  utterance: Get right in under the monitor, that's where the dust collects.
  expect:
    outcome: change
    position:
      at:
        near: computer monitor
      toward: computer monitor
- id: obj-dsk-pos-shift-left
  trajectory: scenes/desk.yaml
  utterance: Shift over to the left a little.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-dsk-pos-my-side
  trajectory: scenes/desk.yaml
  utterance: Come a bit nearer to my side of the desk.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-dsk-pos-lamp-clear
  trajectory: scenes/desk.yaml
  utterance: Stay clear of the lamp, the base is a bit wobbly.
  expect:
    outcome: change
    position:
      at:
        near: desk lamp
      away_from: desk lamp
- id: obj-dsk-pos-shift-right
  trajectory: scenes/desk.yaml
  utterance: Move everything over to the right a few centimetres.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-dsk-stage-approach-slow
  trajectory: scenes/desk.yaml
  utterance: When you're coming in to start, slow it right down.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: obj-dsk-stage-retreat-fast
  trajectory: scenes/desk.yaml
  utterance: Once you've finished you can whizz back out quicker.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: obj-dsk-multi-glass-slow-soft
  trajectory: scenes/desk.yaml
  utterance: Slower and gentler around the water glass.
  expect:
    outcome: change
    velocity:
      at:
        near: water glass
      factor: down
      unchanged: [3, 4, 5, 9, 10, 11, 12]
    force:
      at:
        near: water glass
      factor: down
      unchanged: [3, 4, 5, 9, 10, 11, 12]
- id: obj-dsk-multi-elbow-grease
  trajectory: scenes/desk.yaml
  utterance: Quicker, and really put some elbow grease into it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-dsk-multi-lamp-slower
  trajectory: scenes/desk.yaml
  utterance: Keep away from the desk lamp and go a little slower overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at:
        near: desk lamp
      away_from: desk lamp
- id: obj-dsk-hist-even-slower
  trajectory: scenes/desk.yaml
  history:
  - utterance: Slow down near the keyboard.
    reply: "keyboard:\n    velocity: 1/2.0\nI'm slowing down near the keyboard."
  utterance: Still too quick there, even slower.
  expect:
    outcome: change
    velocity:
      at:
        near: keyboard
      factor: down
      unchanged: [3, 7, 8, 12]
- id: obj-dsk-hist-put-back
  trajectory: scenes/desk.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Actually no, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-dsk-hist-meant-lamp
  trajectory: scenes/desk.yaml
  history:
  - utterance: Be gentler by the monitor.
    reply: "computer monitor:\n    force: 1/2.0\nI'll be gentler near the monitor."
  utterance: Sorry, not the monitor, I meant the lamp.
  expect:
    outcome: change
    force:
      at:
        near: desk lamp
      factor: down
      unchanged: [1, 5, 6, 7, 8, 14]
- id: obj-dsk-hist-clar-answer
  trajectory: scenes/desk.yaml
  history:
  - utterance: That's not quite right by the glass.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the water glass?"
  utterance: Not so close to it.
  expect:
    outcome: change
    position:
      at:
        near: water glass
      away_from: water glass
- id: obj-dsk-asr-lamb
  trajectory: scenes/desk.yaml
  utterance: slow down near the desk lamb
  expect:
    outcome: change
    velocity:
      at:
        near: desk lamp
      factor: down
      unchanged: [1, 5, 6, 7, 8, 9, 10, 14]
- id: obj-dsk-asr-key-bored
  trajectory: scenes/desk.yaml
  utterance: press harder buy the key bored
  expect:
    outcome: change
    force:
      at:
        near: keyboard
      factor: up
      unchanged: [3, 7, 8, 12]
- id: obj-dsk-asr-water-class
  trajectory: scenes/desk.yaml
  utterance: keep away from the water class please
  expect:
    outcome: change
    position:
      at:
        near: water glass
      away_from: water glass
- id: obj-dsk-asr-fast-or
  trajectory: scenes/desk.yaml
  utterance: can you go a bit fast or
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-dsk-stop-cable
  trajectory: scenes/desk.yaml
  utterance: Stop, stop, the cable's caught on something!
  expect:
    outcome: stop
- id: obj-dsk-stop-plenty
  trajectory: scenes/desk.yaml
  utterance: Okay, please stop now, that's plenty.
  expect:
    outcome: stop
- id: obj-dsk-stop-non-rushing
  trajectory: scenes/desk.yaml
  utterance: Stop rushing, there's no hurry.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-dsk-stop-non-bumping
  trajectory: scenes/desk.yaml
  utterance: Can you stop bumping into my keyboard?
  expect:
    outcome: change
    position:
      at:
        near: keyboard
      away_from: keyboard
- id: obj-dsk-clar-dont-love
  trajectory: scenes/desk.yaml
  utterance: Hmm, I don't love how that's going.
  expect:
    outcome: clarify
- id: obj-dsk-clar-screen
  trajectory: scenes/desk.yaml
  utterance: Something's a bit off round the computer screen.
  expect:
    outcome: clarify
- id: obj-dsk-ign-lamp-gift
  trajectory: scenes/desk.yaml
  utterance: My grandson gave me that lamp for Christmas.
  expect:
    outcome: ignore
- id: obj-dsk-ign-tea
  trajectory: scenes/desk.yaml
  utterance: I could murder a cup of tea.
  expect:
    outcome: ignore
- id: obj-dsk-imp-printer
  trajectory: scenes/desk.yaml
  utterance: Mind the printer when you go past it.
  expect:
    outcome: no_change
- id: obj-dsk-imp-polish
  trajectory: scenes/desk.yaml
  utterance: Put a bit of polish on the cloth first.
  expect:
    outcome: no_change
