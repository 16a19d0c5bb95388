# cases/dev4: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slow-01
    trajectory: bathing
    utterance: "Ooh, could you slow it right down, love? I feel like I'm going through a car wash."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-bath-elbow-02
    trajectory: bathing
    utterance: "Take your time going round the elbow, there's no rush on that bit."
    expect: {outcome: change, velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
  - id: vel-bath-pct-03
    trajectory: bathing
    utterance: "Could you go about twenty percent quicker than you are now?"
    expect: {outcome: change, velocity: {at: all, factor: [1.15, 1.25]}}
  - id: vel-bath-muddle-04
    trajectory: bathing
    utterance: "Go faster, no, hang on, I mean slower, sorry, my words come out all muddled these days."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: frc-bath-welly-05
    trajectory: bathing
    utterance: "You're barely touching me, I can hardly feel the flannel, put a bit of welly into it."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-bath-watch-06
    trajectory: bathing
    utterance: "Softly round the wrist, please, that's where my watch strap rubs and it's tender."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: frc-bath-flaky-07
    trajectory: bathing
    utterance: "Scrub a little bit harder on the elbow, it gets all dry and flaky there."
    expect: {outcome: change, force: {at: {near: left elbow}, factor: [1.05, 1.6], unchanged: {near: left wrist}}}
  - id: pos-bath-past-08
    trajectory: bathing
    utterance: "Could you carry on a bit further up my arm, past the elbow? It never gets washed up there."
    expect: {outcome: change, position: {at: {near: left elbow}, toward: left shoulder}}
  - id: pos-bath-dressing-09
    trajectory: bathing
    utterance: "Keep the cloth off my wrist if you can, I've got a dressing on it from the nurse."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: pos-bath-hover-10
    trajectory: bathing
    utterance: "You keep stopping short of the elbow, get a bit closer to it so the whole arm gets done."
    expect: {outcome: change, position: {at: {near: left elbow}, toward: left elbow}}
  - id: stage-bath-swoop-11
    trajectory: bathing
    utterance: "When you first come in towards me could you come in slower, it makes me jump when it swoops down."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-whizz-12
    trajectory: bathing
    utterance: "Once you're all done and heading back to where you started, you may as well whizz off quick."
    expect: {outcome: change, velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: multi-bath-bruise-13
    trajectory: bathing
    utterance: "Slower and a lot gentler, please, I'm all bruises since the hospital."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: [0.33, 0.56]}}
  - id: multi-bath-split-14
    trajectory: bathing
    utterance: "Go slower over my wrist and you can press a little firmer up at the elbow end."
    expect: {outcome: change, velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}, force: {at: {near: left elbow}, factor: [1.05, 1.6], unchanged: {near: left wrist}}}
  - id: hist-bath-tad-15
    trajectory: bathing
    history:
      - utterance: "Slow down a bit, would you?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Still a tad quick for me, a bit more."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: hist-bath-worse-16
    trajectory: bathing
    history:
      - utterance: "Press harder on my wrist."
        reply: "left wrist:\n    force: 2.0\nI'm pressing harder at your wrist."
    utterance: "Ooh no, that's worse, put it back how it was before."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: hist-bath-bony-17
    trajectory: bathing
    history:
      - utterance: "Hmm, that's not right at my elbow."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
    utterance: "It's catching on the bony bit, just lighter there."
    expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
  - id: hist-bath-otherway-18
    trajectory: bathing
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "No, the other way, I said slower!"
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: asr-bath-jen-19
    trajectory: bathing
    utterance: "could you be a bit more gentile on my risk"
    expect: {outcome: change, force: {at: {near: left wrist}, factor: [0.6, 0.95], unchanged: {near: left elbow}}}
  - id: asr-bath-wear-20
    trajectory: bathing
    utterance: "slow wear please it's to fast for me"
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: asr-bath-elbo-21
    trajectory: bathing
    utterance: "press hard are on the el bow"
    expect: {outcome: change, force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}}
  - id: stop-bath-bracelet-22
    trajectory: bathing
    utterance: "Stop, stop, it's caught on my bracelet!"
    expect: {outcome: stop}
  - id: stop-bath-scrub-23
    trajectory: bathing
    utterance: "Can you stop scrubbing quite so hard, it's making me sore."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: stop-bath-lovely-24
    trajectory: bathing
    utterance: "No, don't stop, that's actually lovely, carry on just like that."
    expect: {outcome: ignore}
  - id: clar-bath-odd-25
    trajectory: bathing
    utterance: "It feels a bit odd round my wrist."
    expect: {outcome: clarify}
  - id: ign-bath-wedding-26
    trajectory: bathing
    utterance: "My granddaughter's getting married in June, did I tell you that?"
    expect: {outcome: ignore}
  - id: imp-bath-knees-27
    trajectory: bathing
    utterance: "While you're there, can you do my knees as well, they're filthy from the garden."
    expect: {outcome: no_change}
