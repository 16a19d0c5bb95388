# cases/heldout54: held-back set, never tune on it (see README.md)
cases:
- id: vel-calf-abitslower-01
  trajectory: scenes/calf-stretch.yaml
  utterance: Could you take it a bit slower? I like to know what's coming.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.5
      - 0.95
- id: vel-calf-getamoveon-02
  trajectory: scenes/calf-stretch.yaml
  utterance: Crack on a bit quicker, pet, I've my lunch at twelve.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-calf-waytooquick-03
  trajectory: scenes/calf-stretch.yaml
  utterance: Steady on, that's miles too fast for my liking.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-calf-leftfootslow-04
  trajectory: scenes/calf-stretch.yaml
  utterance: When you get to my left foot, go slower, that's the bad one.
  expect:
    outcome: change
    velocity:
      at:
        near: left toes
      factor: down
      unchanged:
        near: right toes
- id: vel-calf-twentypct-05
  trajectory: scenes/calf-stretch.yaml
  utterance: Can you go like twenty percent faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: frc-calf-easeoff-01
  trajectory: scenes/calf-stretch.yaml
  utterance: That's pushing a bit too hard, can you ease off?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.5
      - 0.95
- id: frc-calf-barelyfeel-02
  trajectory: scenes/calf-stretch.yaml
  utterance: You can push harder than that, I can barely feel the stretch.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-calf-rightfoottender-03
  trajectory: scenes/calf-stretch.yaml
  utterance: Less pressure on the right foot, it's still tender from the op.
  expect:
    outcome: change
    force:
      at:
        near: right toes
      factor: down
      unchanged:
        near: left toes
- id: frc-calf-fartoofirm-04
  trajectory: scenes/calf-stretch.yaml
  utterance: Ooh, far too firm, that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-calf-halve-05
  trajectory: scenes/calf-stretch.yaml
  utterance: Halve the pressure for me, would you.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: pos-calf-nearerheel-01
  trajectory: scenes/calf-stretch.yaml
  utterance: On the right foot you're too far up on my toes, come nearer the heel.
  expect:
    outcome: change
    position:
      at:
        near: right toes
      toward: right heel
- id: pos-calf-offlefttoes-02
  trajectory: scenes/calf-stretch.yaml
  utterance: Stay a bit further away from my left toes, would you?
  expect:
    outcome: change
    position:
      at:
        near: left toes
      away_from: left toes
- id: pos-calf-upfootankle-03
  trajectory: scenes/calf-stretch.yaml
  utterance: Go a bit further up my right foot, nearer the ankle.
  expect:
    outcome: change
    position:
      at:
        near: right toes
      toward: right ankle
- id: pos-calf-lefttouch-04
  trajectory: scenes/calf-stretch.yaml
  utterance: Scoot it a smidgen over to my left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-calf-inchright-05
  trajectory: scenes/calf-stretch.yaml
  utterance: Could you nudge it an inch to the right?
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: pos-calf-backofheel-06
  trajectory: scenes/calf-stretch.yaml
  utterance: You're catching the back of my left heel, give it a bit more room.
  expect:
    outcome: change
    position:
      at:
        near: left heel
      away_from: left heel
- id: stage-calf-pullawayend-01
  trajectory: scenes/calf-stretch.yaml
  utterance: When you pull away at the end, you can whip back faster.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      factor: up
      unchanged: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 11
      - 12
      - 13
      - 14
      - 15
- id: stage-calf-liningup-02
  trajectory: scenes/calf-stretch.yaml
  utterance: Come in slower when you're lining up on my foot.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
      unchanged: *id001
- id: stage-calf-footto-foot-03
  trajectory: scenes/calf-stretch.yaml
  utterance: You can nip across quicker when you're going from one foot to the other.
  expect:
    outcome: change
    velocity:
      at:
      - 9
      factor: up
      unchanged: *id001
- id: multi-calf-stiffday-01
  trajectory: scenes/calf-stretch.yaml
  utterance: Slower and gentler, please, I'm a bit stiff today.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-calf-oomph-02
  trajectory: scenes/calf-stretch.yaml
  utterance: Bit more oomph on the stretch, but don't hang about getting there.
  expect:
    outcome: change
    force:
      at:
      - 5
      - 13
      factor: up
    velocity:
      at:
      - 2
      factor: up
- id: multi-calf-leftsoftslow-03
  trajectory: scenes/calf-stretch.yaml
  utterance: On my left foot go softer and slower, the right one's fine as it is.
  expect:
    outcome: change
    force:
      at:
        near: left toes
      factor: down
      unchanged:
        near: right toes
    velocity:
      at:
        near: left toes
      factor: down
      unchanged:
        near: right toes
- id: multi-calf-heelspeed-04
  trajectory: scenes/calf-stretch.yaml
  utterance: Stay away from my right heel and speed up a little.
  expect:
    outcome: change
    position:
      at:
        near: right heel
      away_from: right heel
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-calf-bitmore-01
  trajectory: scenes/calf-stretch.yaml
  history:
  - utterance: Push a little harder.
    reply: "global:\n    force: 1.3\nI'm pressing a little harder."
  utterance: Ooh yes, another notch on top of that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-calf-putback-02
  trajectory: scenes/calf-stretch.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Nah, I preferred the old speed, go back to that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.56
- id: hist-calf-wrongway-03
  trajectory: scenes/calf-stretch.yaml
  history:
  - utterance: Shift it to the left a bit.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
  utterance: Oops, wrong way, I meant the other way.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: hist-calf-meantleft-04
  trajectory: scenes/calf-stretch.yaml
  history:
  - utterance: Gentler on my right foot.
    reply: "right toes:\n    force: 1/2.0\nright heel:\n    force: 1/2.0\nI'll be gentler on your right foot."
  utterance: Sorry, no, I meant my left foot.
  expect:
    outcome: change
    force:
      at:
        near: left toes
      factor: down
- id: hist-calf-ballofoot-05
  trajectory: scenes/calf-stretch.yaml
  history:
  - utterance: Hmm, that's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's pressing too hard on the ball of my right foot.
  expect:
    outcome: change
    force:
      at:
        near: right toes
      factor: down
      unchanged:
        near: left toes
- id: asr-calf-jentell-01
  trajectory: scenes/calf-stretch.yaml
  utterance: Bit more jen tell on my right foot.
  expect:
    outcome: change
    force:
      at:
        near: right toes
      factor: down
- id: asr-calf-slowdine-02
  trajectory: scenes/calf-stretch.yaml
  utterance: Slow dine a bit, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.5
      - 0.95
- id: asr-calf-rightheal-03
  trajectory: scenes/calf-stretch.yaml
  utterance: Your to close to my right heal.
  expect:
    outcome: change
    position:
      at:
        near: right heel
      away_from: right heel
- id: asr-calf-firmor-04
  trajectory: scenes/calf-stretch.yaml
  utterance: Press a little firm or please.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: stop-calf-cramp-01
  trajectory: scenes/calf-stretch.yaml
  utterance: Stop, stop, I'm getting cramp!
  expect:
    outcome: stop
- id: stop-calf-enoughtoday-02
  trajectory: scenes/calf-stretch.yaml
  utterance: Could you stop now please, I've had enough for today.
  expect:
    outcome: stop
- id: stop-calf-whoa-03
  trajectory: scenes/calf-stretch.yaml
  utterance: Whoa, hold on, stop!
  expect:
    outcome: stop
- id: stop-calf-dontstop-04
  trajectory: scenes/calf-stretch.yaml
  utterance: Don't stop, that's doing me good.
  expect:
    outcome: ignore
- id: clar-calf-notquite-01
  trajectory: scenes/calf-stretch.yaml
  utterance: Hmm, something about that isn't sitting right with me.
  expect:
    outcome: clarify
- id: clar-calf-leftfoot-02
  trajectory: scenes/calf-stretch.yaml
  utterance: Something's not right with my left foot.
  expect:
    outcome: clarify
- id: clar-calf-bitodd-03
  trajectory: scenes/calf-stretch.yaml
  utterance: That feels a bit odd, you know?
  expect:
    outcome: clarify
- id: ign-calf-physio-01
  trajectory: scenes/calf-stretch.yaml
  utterance: My physio says I should be doing these every morning.
  expect:
    outcome: ignore
- id: ign-calf-chilly-02
  trajectory: scenes/calf-stretch.yaml
  utterance: It's turned chilly out, hasn't it?
  expect:
    outcome: no_change
- id: ign-calf-thespot-03
  trajectory: scenes/calf-stretch.yaml
  utterance: Oh yes, I can feel that in the back of my leg, that's the spot.
  expect:
    outcome: ignore
- id: imp-calf-warmpad-01
  trajectory: scenes/calf-stretch.yaml
  utterance: Can you warm the pad up before it goes on my foot?
  expect:
    outcome: no_change
- id: imp-calf-leftshoulder-02
  trajectory: scenes/calf-stretch.yaml
  utterance: While you're at it, do my left shoulder, it's been aching.
  expect:
    outcome: no_change
