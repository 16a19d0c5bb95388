# cases/heldout36: held-back set, never tune on it (see README.md)
cases:
- id: vel-wrist-touchslower-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Could you slow it down a touch? It's a bit quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-wrist-getamoveon-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Chop chop, pet, you can do my wrists a fair bit quicker than this.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-wrist-rightslow-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Take it slower on my right wrist, that's the bad one.
  expect:
    outcome: change
    velocity:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: left wrist
- id: vel-wrist-waytoofast-04
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Whoa, that's way too fast, much slower please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-wrist-pickup-05
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: I think you could pick up the pace just a little bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-wrist-barely-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: You can press a bit harder, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 2.5
- id: frc-wrist-leftouch-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Ooh, that's too much pressure on my left wrist.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: right wrist
- id: frc-wrist-sorejoints-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Gentler please, my joints are sore today.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-wrist-digin-04
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Really dig in there, don't be shy with it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-wrist-tadlighter-05
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Just a tad lighter on the pressure, if you would.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: pos-wrist-upleftarm-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Could you go a little further up my left arm? The sore bit's more towards the elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-wrist-offrighthand-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: You're getting too close to my right hand, keep off the hand a bit.
  expect:
    outcome: change
    position:
      at:
        closest: right hand
        count: 2
      away_from: right hand
- id: pos-wrist-shiftleft-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Shift it over to the left a smidge, you're right on the bony bit.
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      - 6
      - 9
      - 10
      - 11
      - 12
      direction: left
- id: pos-wrist-downpalm-04
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Come down towards my right hand a bit, the ache is nearer the palm.
  expect:
    outcome: change
    position:
      at:
        near: right wrist
      toward: right hand
- id: pos-wrist-weehigher-05
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Keep it a wee bit higher, would you?
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      - 6
      - 9
      - 10
      - 11
      - 12
      direction: up
- id: pos-wrist-stayonright-06
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Stay closer to my right wrist itself, you keep wandering off it.
  expect:
    outcome: change
    position:
      at:
        near: right wrist
      toward: right wrist
- id: stage-wrist-wayout-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: On your way back out, you can go quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 14
      - 15
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 9
      - 10
      - 11
      - 12
- id: stage-wrist-madejump-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: When you first reach over to my wrist, come in slower, you made me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 9
      - 10
      - 11
      - 12
- id: stage-wrist-across-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: When you're moving across from one wrist to the other, speed that bit up.
  expect:
    outcome: change
    velocity:
      at:
      - 7
      - 8
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 9
      - 10
      - 11
      - 12
- id: multi-wrist-slowsoft-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Could you go slower and be a bit softer on the wrists?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.55
      - 0.95
- id: multi-wrist-rightfirmfast-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Push a little harder on my right wrist, and you can speed up generally.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor:
      - 1.03
      - 1.7
      unchanged:
        near: left wrist
    velocity:
      at: all
      factor: up
- id: multi-wrist-fastavoid-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Faster, but keep away from my left hand.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        closest: left hand
        count: 2
      away_from: left hand
- id: multi-wrist-heavyslow-04
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: That's heavy-handed and dead slow; lighten up and move along a bit quicker.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    velocity:
      at: all
      factor:
      - 1.05
      - 1.7
- id: hist-wrist-slowagain-01
  trajectory: scenes/carpal-wrist-rub.yaml
  history:
  - utterance: Bit slower, please.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Still too fast, slower again.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-wrist-putback-02
  trajectory: scenes/carpal-wrist-rub.yaml
  history:
  - utterance: Press harder on my right wrist.
    reply: "right wrist:\n    force: 2.0\nI'm pressing harder on your right wrist."
  utterance: No, that's worse, put it back how it was.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: left wrist
- id: hist-wrist-meantright-03
  trajectory: scenes/carpal-wrist-rub.yaml
  history:
  - utterance: Gentler on my left wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'm being gentler on your left wrist."
  utterance: Sorry, I meant my right wrist, not the left one.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
- id: hist-wrist-easeoff-04
  trajectory: scenes/carpal-wrist-rub.yaml
  history:
  - utterance: It feels funny round my left wrist.
    reply: "global:\n    clarification: true\nWhat would you like me to change around your left wrist?"
  utterance: Too rough, I suppose, just ease off there.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: right wrist
- id: hist-wrist-thatway-05
  trajectory: scenes/carpal-wrist-rub.yaml
  history:
  - utterance: Move a touch to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
  utterance: Bit more that way.
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      - 6
      - 9
      - 10
      - 11
      - 12
      direction: left
- id: asr-wrist-slowor-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Can you go slow or on my wrists please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-wrist-gentile-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Be more Gentile on my right rest.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: left wrist
- id: asr-wrist-hardher-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Press hard her on my left risk.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: up
      unchanged:
        near: right wrist
- id: asr-wrist-father-04
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Could you go father up my left arm.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stop-wrist-hurting-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Stop, stop, you're hurting my wrist!
  expect:
    outcome: stop
- id: stop-wrist-loo-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Okay, please stop now, I need the loo.
  expect:
    outcome: stop
- id: stop-wrist-phone-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Can you stop for a moment? My phone's ringing.
  expect:
    outcome: stop
- id: stop-wrist-notstop-04
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Stop pushing so hard on my left wrist.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: right wrist
- id: clar-wrist-notsure-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Hmm, I'm not sure about that rubbing.
  expect:
    outcome: clarify
- id: clar-wrist-rightwrist-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: That's not quite right on my right wrist.
  expect:
    outcome: clarify
- id: clar-wrist-odd-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: It feels a bit odd, somehow.
  expect:
    outcome: clarify
- id: ign-wrist-daughter-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: My daughter's bringing the grandkids round after school.
  expect:
    outcome: ignore
- id: ign-wrist-tablets-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: These tablets the doctor gave me are useless.
  expect:
    outcome: ignore
- id: ign-wrist-raining-03
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Has that drizzle let up yet, do you reckon?
  expect:
    outcome: no_change
- id: imp-wrist-neck-01
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Could you do my neck as well while you're at it?
  expect:
    outcome: no_change
- id: imp-wrist-warmcream-02
  trajectory: scenes/carpal-wrist-rub.yaml
  utterance: Could you warm that gel up a bit first, it's like ice.
  expect:
    outcome: no_change
