# cases/dev4: held-back set, never tune on it (see README.md)
# Writer C. Object scene: bathroom sink surround (scenes/sink-surround.yaml).
cases:
  - id: obj-snk-vel-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Ooh, hang on, that's a bit quick for me, love, could you take it a bit steadier?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-snk-vel-02
    trajectory: scenes/sink-surround.yaml
    utterance: "You can get a move on, it's only the sink, not the crown jewels."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-snk-vel-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Ease off the speed a little when you're going past my toothbrush mug, it's wobbly."
    expect:
      outcome: change
      velocity: {at: {near: toothbrush cup}, factor: [0.6, 0.97], unchanged: {near: denture pot}}
  - id: obj-snk-vel-04
    trajectory: scenes/sink-surround.yaml
    utterance: "Right along the back where the tap is you can go a good bit quicker, there's nothing there to knock over."
    expect:
      outcome: change
      velocity: {at: {near: mixer tap}, factor: up, unchanged: {near: toothbrush cup}}
  - id: obj-snk-vel-05
    trajectory: scenes/sink-surround.yaml
    utterance: "Faster around the toothbrush cup, no, sorry, the denture pot, I always get those two muddled."
    expect:
      outcome: change
      velocity: {at: {near: denture pot}, factor: up, unchanged: {near: toothbrush cup}}
  - id: obj-snk-vel-06
    trajectory: scenes/sink-surround.yaml
    utterance: "Bump the overall speed up by about thirty percent, would you."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.35]}
  - id: obj-snk-frc-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Give it a proper scrub this time, there's dried toothpaste all over the place."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-snk-frc-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Gosh, you're leaning on it like you're trying to push it through the floor, ease up."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-snk-frc-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Press a wee bit harder just around the soap, the pump leaves a sticky ring underneath."
    expect:
      outcome: change
      force: {at: {near: hand soap}, factor: [1.03, 1.6], unchanged: {near: nail brush}}
  - id: obj-snk-frc-04
    trajectory: scenes/sink-surround.yaml
    utterance: "Not so heavy-handed by the denture pot, if that goes over my teeth end up on the floor."
    expect:
      outcome: change
      force: {at: {near: denture pot}, factor: down, unchanged: {near: toothbrush cup}}
  - id: obj-snk-frc-05
    trajectory: scenes/sink-surround.yaml
    utterance: "That's barely touching, it's just smearing the water about."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-snk-pos-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Get right in close to the base of the tap, that's where all the limescale builds up."
    expect:
      outcome: change
      position: {at: {near: mixer tap}, toward: mixer tap}
  - id: obj-snk-pos-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Give the toothbrush cup a wide berth, it tips over if you so much as look at it."
    expect:
      outcome: change
      position: {at: {near: toothbrush cup}, away_from: toothbrush cup}
  - id: obj-snk-pos-03
    trajectory: scenes/sink-surround.yaml
    utterance: "You're going a bit close to my dentures for my liking."
    expect:
      outcome: change
      position: {at: {near: denture pot}, away_from: denture pot}
  - id: obj-snk-pos-04
    trajectory: scenes/sink-surround.yaml
    utterance: "Don't be shy round the nail brush, go right up to it, it's filthy under there."
    expect:
      outcome: change
      position: {at: {near: nail brush}, toward: nail brush}
  - id: obj-snk-pos-05
    trajectory: scenes/sink-surround.yaml
    utterance: "Keep further off the soap dispenser, or you'll have it in the basin."
    expect:
      outcome: change
      position: {at: {near: hand soap}, away_from: hand soap}
  - id: obj-snk-shift-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Shift the whole lot a couple of centimetres to the left."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-snk-shift-02
    trajectory: scenes/sink-surround.yaml
    utterance: "You're missing the strip right at the back by the tiles, go further towards the wall."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-snk-shift-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Bring it a touch more towards me, the front lip isn't getting done."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-snk-shift-04
    trajectory: scenes/sink-surround.yaml
    utterance: "Move over to my right a smidge, would you, you're nearly off the end on this side."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-snk-shift-05
    trajectory: scenes/sink-surround.yaml
    utterance: "Raise the cloth a centimetre or so, it's dragging on the grout."
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: obj-snk-stage-01
    trajectory: scenes/sink-surround.yaml
    utterance: "When you're done and heading back, you can whizz along, no need to dawdle."
    expect:
      outcome: change
      velocity: {at: [15, 16], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: obj-snk-stage-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Take the bit where you come swooping in from the side more gently, slower, I mean, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: obj-snk-stage-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Once you've let go of the counter, slow right down till you're back where you started."
    expect:
      outcome: change
      velocity: {at: [15, 16], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: obj-snk-stage-04
    trajectory: scenes/sink-surround.yaml
    utterance: "Can we try just the wiping part at one and a half times the speed and leave the moves in and out as they are?"
    expect:
      outcome: change
      velocity: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14], factor: [1.45, 1.55], unchanged: [1, 2, 15, 16]}
  - id: obj-snk-multi-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Round my teeth pot, slower and a lighter touch, if you would."
    expect:
      outcome: change
      velocity: {at: {near: denture pot}, factor: down, unchanged: {near: toothbrush cup}}
      force: {at: {near: denture pot}, factor: down, unchanged: {near: toothbrush cup}}
  - id: obj-snk-multi-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Speed it up overall, but stay well clear of that toothbrush cup."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: toothbrush cup}, away_from: toothbrush cup}
  - id: obj-snk-multi-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Scrub harder everywhere and go a bit more to the right while you're at it."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: all, direction: right}
  - id: obj-snk-multi-04
    trajectory: scenes/sink-surround.yaml
    utterance: "Along the back by the tap, slow down and press harder, that limescale needs shifting."
    expect:
      outcome: change
      velocity: {at: {near: mixer tap}, factor: down, unchanged: {near: toothbrush cup}}
      force: {at: {near: mixer tap}, factor: up, unchanged: {near: nail brush}}
  - id: obj-snk-multi-05
    trajectory: scenes/sink-surround.yaml
    utterance: "If you don't mind me saying, you're a bit heavy on the whole counter, and afterwards, when you're going back to wherever you park yourself, there's no need to charge off like that."
    expect:
      outcome: change
      force: {at: all, factor: down}
      velocity: {at: [15, 16], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: obj-snk-hist-01
    trajectory: scenes/sink-surround.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Bit more than that, it's still too quick."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: obj-snk-hist-02
    trajectory: scenes/sink-surround.yaml
    history:
      - utterance: "Press harder round the soap."
        reply: "hand soap:\n    force: 2.0\nI'm pressing harder around the hand soap."
    utterance: "Oops, no, put that back how it was, my mistake."
    expect:
      outcome: change
      force: {at: {near: hand soap}, factor: down, unchanged: {near: nail brush}}
  - id: obj-snk-hist-03
    trajectory: scenes/sink-surround.yaml
    history:
      - utterance: "Scoot a bit to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "Wrong way, other direction."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-snk-hist-04
    trajectory: scenes/sink-surround.yaml
    history:
      - utterance: "That's not right by the taps."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the tap?"
    utterance: "It's rushing, it wants to take its time there."
    expect:
      outcome: change
      velocity: {at: {near: mixer tap}, factor: down, unchanged: {near: toothbrush cup}}
  - id: obj-snk-hist-05
    trajectory: scenes/sink-surround.yaml
    history:
      - utterance: "Keep away from the denture pot."
        reply: "denture pot:\n    attract: 1/2.0\nI'll keep further away from your denture pot."
    utterance: "Sorry, not the dentures, I meant the toothbrush mug."
    expect:
      outcome: change
      position: {at: {near: toothbrush cup}, away_from: toothbrush cup}
  - id: obj-snk-hist-06
    trajectory: scenes/sink-surround.yaml
    history:
      - utterance: "Go a bit faster."
        reply: "global:\n    velocity: 1.5\nI'm going a little faster."
    utterance: "Yes, that's the ticket, same again."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.2, 1.8]}
  - id: obj-snk-hist-07
    trajectory: scenes/sink-surround.yaml
    history:
      - utterance: "Gentler around the nail brush."
        reply: "nail brush:\n    force: 1/2.0\nI'll be gentler around the nail brush."
      - utterance: "Even gentler."
        reply: "nail brush:\n    force: 1/2.0\nI'm being even gentler around the nail brush."
    utterance: "Hmm, now it's hardly touching it, go back up a touch."
    expect:
      outcome: change
      force: {at: {near: nail brush}, factor: [1.03, 1.8], unchanged: {near: hand soap}}
  - id: obj-snk-asr-01
    trajectory: scenes/sink-surround.yaml
    utterance: "slow her round the tooth brush cop"
    expect:
      outcome: change
      velocity: {at: {near: toothbrush cup}, factor: down, unchanged: {near: denture pot}}
  - id: obj-snk-asr-02
    trajectory: scenes/sink-surround.yaml
    utterance: "press harder by the hands up"
    expect:
      outcome: change
      force: {at: {near: hand soap}, factor: up, unchanged: {near: nail brush}}
  - id: obj-snk-asr-03
    trajectory: scenes/sink-surround.yaml
    utterance: "could you keep a weigh from the denture pod"
    expect:
      outcome: change
      position: {at: {near: denture pot}, away_from: denture pot}
  - id: obj-snk-asr-04
    trajectory: scenes/sink-surround.yaml
    utterance: "gentle or near the nail bush please"
    expect:
      outcome: change
      force: {at: {near: nail brush}, factor: down, unchanged: {near: hand soap}}
  - id: obj-snk-stop-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Stop! Stop, the cup's going over!"
    expect:
      outcome: stop
  - id: obj-snk-stop-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Okay, that'll do, please stop now."
    expect:
      outcome: stop
  - id: obj-snk-stop-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Stop barging into the soap, will you."
    expect:
      outcome: change
      position: {at: {near: hand soap}, away_from: hand soap}
  - id: obj-snk-stop-04
    trajectory: scenes/sink-surround.yaml
    utterance: "Can you stop dawdling, I want to get my teeth in before the bus comes."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-snk-stop-05
    trajectory: scenes/sink-surround.yaml
    utterance: "No, don't stop, carry on, I was talking to my husband."
    expect:
      outcome: ignore
  - id: obj-snk-clar-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Hmm. Not like that, no."
    expect:
      outcome: clarify
  - id: obj-snk-clar-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Something's a bit off around the taps."
    expect:
      outcome: clarify
  - id: obj-snk-clar-03
    trajectory: scenes/sink-surround.yaml
    utterance: "I don't know, it just doesn't look right to me."
    expect:
      outcome: clarify
  - id: obj-snk-ign-01
    trajectory: scenes/sink-surround.yaml
    utterance: "My daughter got me that toothbrush mug in Whitby, you know."
    expect:
      outcome: ignore
  - id: obj-snk-ign-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Have you got the kettle on, Margaret?"
    expect:
      outcome: ignore
  - id: obj-snk-ign-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Ooh, that's come up lovely, you can see your face in it."
    expect:
      outcome: ignore
  - id: obj-snk-imp-01
    trajectory: scenes/sink-surround.yaml
    utterance: "Wipe round the shampoo bottle as well while you're at it."
    expect:
      outcome: no_change
  - id: obj-snk-imp-02
    trajectory: scenes/sink-surround.yaml
    utterance: "Can you run the hot water for me so it's ready?"
    expect:
      outcome: no_change
  - id: obj-snk-imp-03
    trajectory: scenes/sink-surround.yaml
    utterance: "Put my teeth back in the pot when you're done, there's a dear."
    expect:
      outcome: no_change
