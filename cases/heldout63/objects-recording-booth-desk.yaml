# cases/heldout63: held-back set, never tune on it (see README.md)
cases:
- id: obj-rbd-vel-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Can you take it about twenty percent slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.75, 0.85]
- id: obj-rbd-vel-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Dude, this is taking forever, pick up the pace a lot.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-rbd-vel-03
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Ease off the speed round the microphone stand, the boom arm's wobbly.
  expect:
    outcome: change
    velocity:
      at: {near: microphone stand}
      factor: down
      unchanged: [3, 5, 7]
- id: obj-rbd-vel-04
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Just zip past the lyric sheets, they only need a quick flick.
  expect:
    outcome: change
    velocity:
      at: {near: lyric sheets}
      factor: up
      unchanged: [3, 9, 13]
- id: obj-rbd-frc-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Lighter touch, please, it's only a bit of dust.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-rbd-frc-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: You can push down a lot more than that, it's barely picking anything up.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-rbd-frc-03
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Be super delicate on the audio interface, the knobs snap off if you look at them.
  expect:
    outcome: change
    force:
      at: {near: audio interface}
      factor: down
      unchanged: [5, 7, 9]
- id: obj-rbd-pos-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Get right up to the desk lamp, there's a ring of dust round the base.
  expect:
    outcome: change
    position:
      at: {near: desk lamp}
      toward: desk lamp
- id: obj-rbd-pos-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Don't get so close to the water bottle, if it tips we're done for.
  expect:
    outcome: change
    position:
      at: {near: water bottle}
      away_from: water bottle
- id: obj-rbd-pos-03
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Shift everything back a little, towards the edge I'm sitting at.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-rbd-pos-04
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Could you nudge it over to the left an inch or so?
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-rbd-pos-05
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Raise the whole path a couple of centimetres, you're snagging the cables.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-rbd-pos-06
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Move over to the right a smidge.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-rbd-stage-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Take the approach slower, it's alarming when you swoop in like that.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [5, 7, 9, 11]
- id: obj-rbd-stage-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Once you've finished and you're pulling away, you can go quicker.
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: up
      unchanged: [4, 6, 8, 10]
- id: obj-rbd-multi-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Go slower and a lot lighter.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-rbd-multi-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Speed it up, but go a bit softer on the pressure around the headphones.
  expect:
    outcome: change
    velocity:
      at: [7, 9, 11, 13]
      factor: up
    force:
      at: {near: headphones}
      factor: down
      unchanged: [7, 9, 11]
- id: obj-rbd-multi-03
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Move a bit closer to the microphone stand and slow down there.
  expect:
    outcome: change
    position:
      at: {near: microphone stand}
      toward: microphone stand
    velocity:
      at: {near: microphone stand}
      factor: down
      unchanged: [3, 5, 7]
- id: obj-rbd-hist-01
  trajectory: scenes/recording-booth-desk.yaml
  history:
  - utterance: Lighter, please.
    reply: "global:\n    force: 1/2.0\nI'm pressing more lightly."
  utterance: Bit more than that, actually, it's still dragging.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-rbd-hist-02
  trajectory: scenes/recording-booth-desk.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
  utterance: Whoops, wrong way, the other way.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-rbd-hist-03
  trajectory: scenes/recording-booth-desk.yaml
  history:
  - utterance: Go faster by the lamp.
    reply: "desk lamp:\n    velocity: 2.0\nI'm going faster near the desk lamp."
  utterance: Nah, scrap that, it was better before you changed it.
  expect:
    outcome: change
    velocity:
      at: {near: desk lamp}
      factor: down
      unchanged: [3, 5, 13]
- id: obj-rbd-hist-04
  trajectory: scenes/recording-booth-desk.yaml
  history:
  - utterance: Be gentler near the headphones.
    reply: "headphones:\n    force: 1/2.0\nI'm being gentler near the headphones."
  utterance: Not the headphones, I meant the audio interface.
  expect:
    outcome: change
    force:
      at: {near: audio interface}
      factor: down
- id: obj-rbd-asr-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: slow down by the had phones
  expect:
    outcome: change
    velocity:
      at: {near: headphones}
      factor: down
      unchanged: [7, 9, 11]
- id: obj-rbd-asr-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: get closer to the audio in a face
  expect:
    outcome: change
    position:
      at: {near: audio interface}
      toward: audio interface
- id: obj-rbd-asr-03
  trajectory: scenes/recording-booth-desk.yaml
  utterance: light a pressure please
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-rbd-asr-04
  trajectory: scenes/recording-booth-desk.yaml
  utterance: press harder round the desk lamb
  expect:
    outcome: change
    force:
      at: {near: desk lamp}
      factor: up
      unchanged: [3, 5, 13]
- id: obj-rbd-stop-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Whoa whoa, stop, stop, the mic!
  expect: {outcome: stop}
- id: obj-rbd-stop-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: We're rolling in ten seconds, stop now please.
  expect: {outcome: stop}
- id: obj-rbd-stop-03
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Can you stop pushing so hard on the lamp base?
  expect:
    outcome: change
    force:
      at: {near: desk lamp}
      factor: down
      unchanged: [3, 5, 13]
- id: obj-rbd-clar-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Eh, I don't love that.
  expect: {outcome: clarify}
- id: obj-rbd-clar-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: That's weird around the headphones.
  expect: {outcome: clarify}
- id: obj-rbd-clar-03
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Nope, not like that, man.
  expect: {outcome: clarify}
- id: obj-rbd-ign-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Can you hear that hum on the left channel?
  expect: {outcome: no_change}
- id: obj-rbd-ign-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Let's do one more take of the chorus after lunch.
  expect: {outcome: ignore}
- id: obj-rbd-imp-01
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Give the pop filter a dust as well.
  expect: {outcome: no_change}
- id: obj-rbd-imp-02
  trajectory: scenes/recording-booth-desk.yaml
  utterance: Go slower near the keyboard.
  expect: {outcome: no_change}
