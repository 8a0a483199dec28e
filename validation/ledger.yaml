# The fidelity ledger: every figure pedimpact is validated on, with its value, its band and the commit
# whose model gave it. `cargo test --release --test suite ledger::` (in CI) regenerates the `set: ci` figures and
# fails when one lies outside `value ± band`; `tools/ledger` regenerates the `set: full` ones (E9's full
# sweeps, 10-15 minutes on 2 cores). How each figure is computed: tests/ledger.rs.
#
# Fields: id (experiment.body-or-scenario[.set].figure), set (ci | full), value, band (twice the figure's
# bootstrap standard deviation over its own members or runs: the model's own scatter, measured by the
# check, never guessed; at least 1e-6 of the value), unit, commit (the commit whose model gave the value),
# reason (one line: why the figure is what it is, or why it moved).
#
# A change that moves a figure beyond its band must update its entry in the same commit: copy the new
# value and band from target/ledger/<set>.yaml (every run of the check writes it), set commit to the
# commit the change is based on and say in `reason`, in one line, why the figure moved.
figures:
- id: e1.puck.worst_slope_error
  set: ci
  value: 0.003519397977513883
  band: 3.5193979775138828e-9
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e2.puck.deceleration_error
  set: ci
  value: -5.751131084616862e-12
  band: 1e-12
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e3.puck.worst_airborne_time_error
  set: ci
  value: 0.04189990410673424
  band: 4.189990410673424e-8
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e4.puck.worst_airborne_distance_error
  set: ci
  value: 0.041899904100726616
  band: 4.189990410072662e-8
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e5.puck.landing_slope_error
  set: ci
  value: 0.024451140947345795
  band: 2.4451140947345795e-8
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e6.puck.searle_slope_error
  set: ci
  value: -0.00486562829887826
  band: 4.86562829887826e-9
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e7.puck.worst_total_travel_error
  set: ci
  value: 0.010016174550511322
  band: 1.001617455051132e-8
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e8.puck.worst_searle_speed_error
  set: ci
  value: 0.007807227718446756
  band: 7.807227718446756e-9
  unit: '%'
  commit: c69f579
  reason: "the puck against the closed forms (SPEC §2), as at c69f579; deterministic, so the band is the resolution"
- id: e1.dummy.worst_slope_error
  set: ci
  value: 0.5224679272641919
  band: 0.027302167096637478
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e2.dummy.deceleration_error
  set: ci
  value: -0.40734006728266575
  band: 0.00015898369695977938
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e3.dummy.worst_airborne_time_error
  set: ci
  value: 0.16013399190865557
  band: 1.6013399190865556e-7
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e4.dummy.worst_airborne_distance_error
  set: ci
  value: 0.1601339919099309
  band: 1.601339919099309e-7
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e5.dummy.landing_slope_error
  set: ci
  value: -2.438520058971383
  band: 0.005487485044288394
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e6.dummy.searle_slope_error
  set: ci
  value: 1.4404324079702355
  band: 0.012800267236019241
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e7.dummy.worst_total_travel_error
  set: ci
  value: 2.918838989739823
  band: 0.007008767463691391
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e8.dummy.worst_searle_speed_error
  set: ci
  value: 0.4683610402955769
  band: 0.005797128317925867
  unit: '%'
  commit: c69f579
  reason: "the default dummy (subject human) against the closed forms, as at c69f579; band from four replicates turned by ±0.1° and ±0.2°"
- id: e9.s1.ci.fit_a
  set: ci
  value: 4.484868390608968
  band: 0.4601940583642869
  unit: mph/√ft
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.fit_b
  set: ci
  value: -1.9471861515699267
  band: 2.5831953617304286
  unit: mph
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.fit_r2
  set: ci
  value: 0.9804477112912438
  band: 0.03249048220109363
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.spearman
  set: ci
  value: 1.0
  band: 0.017653178301170296
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.median_throw_20mph
  set: ci
  value: 6.756392964632431
  band: 0.051732038317769104
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.median_throw_30mph
  set: ci
  value: 16.879936276394837
  band: 0.4742775312685782
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.median_throw_40mph
  set: ci
  value: 25.070482919063274
  band: 1.9620280855755259
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.members_below_searle_min
  set: ci
  value: 1.0
  band: 1.6404129888138983
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s1.ci.members_below_searle_min_from_launch
  set: ci
  value: 0.0
  band: 1.0e-12
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy, the 140-run CI subset: no member below Searle's minimum from its launch point and height (tests/e9_plausibility.rs's bound); a count of 0 has no bootstrap spread, so one member below fails"
- id: e9.s1.ci.worst_health
  set: ci
  value: 3.3517307621880925
  band: 1.1717831482488117
  unit: mm
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.fit_a
  set: ci
  value: 5.8492296514915685
  band: 0.5042625596720649
  unit: mph/√ft
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.fit_b
  set: ci
  value: -10.483406168474708
  band: 3.064646806667555
  unit: mph
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.fit_r2
  set: ci
  value: 0.9211126498858256
  band: 0.03950666689926012
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.spearman
  set: ci
  value: 0.9642857142857143
  band: 0.04322645376380482
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.median_throw_20mph
  set: ci
  value: 7.518976774920691
  band: 0.5618600088323208
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.median_throw_30mph
  set: ci
  value: 17.49543687748627
  band: 0.7631744914411432
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.median_throw_40mph
  set: ci
  value: 18.822883141485615
  band: 2.7497779650486245
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.members_below_searle_min
  set: ci
  value: 2.0
  band: 2.3991413874519605
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s2.ci.members_below_searle_min_from_launch
  set: ci
  value: 0.0
  band: 1.0e-12
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy, the 140-run CI subset: no member below Searle's minimum from its launch point and height (tests/e9_plausibility.rs's bound); a count of 0 has no bootstrap spread, so one member below fails"
- id: e9.s2.ci.worst_health
  set: ci
  value: 6.488940417500894
  band: 0.823650678997945
  unit: mm
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.fit_a
  set: ci
  value: 4.33913084325546
  band: 0.5168477085343178
  unit: mph/√ft
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.fit_b
  set: ci
  value: -1.2678957457178477
  band: 2.726774871744088
  unit: mph
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.fit_r2
  set: ci
  value: 0.988984633740108
  band: 0.05266697548379101
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.spearman
  set: ci
  value: 1.0
  band: 0.05366287958801087
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.median_throw_20mph
  set: ci
  value: 6.734295067378649
  band: 0.03794994243901865
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.median_throw_30mph
  set: ci
  value: 16.896635960497218
  band: 0.5208288729338496
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.median_throw_40mph
  set: ci
  value: 26.44214980864042
  band: 2.1619206545043617
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.members_below_searle_min
  set: ci
  value: 0.0
  band: 1e-12
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s3.ci.members_below_searle_min_from_launch
  set: ci
  value: 0.0
  band: 1.0e-12
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy, the 140-run CI subset: no member below Searle's minimum from its launch point and height (tests/e9_plausibility.rs's bound); a count of 0 has no bootstrap spread, so one member below fails"
- id: e9.s3.ci.worst_health
  set: ci
  value: 3.0344795434267997
  band: 0.7571234533976219
  unit: mm
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.fit_a
  set: ci
  value: 4.5138302039533675
  band: 0.769037296758156
  unit: mph/√ft
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.fit_b
  set: ci
  value: -3.2284275103057958
  band: 4.802266844170311
  unit: mph
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.fit_r2
  set: ci
  value: 0.9553693637832374
  band: 0.028476998328991754
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.spearman
  set: ci
  value: 1.0
  band: 0.017653178301170254
  unit: '1'
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.median_throw_20mph
  set: ci
  value: 7.568700857334604
  band: 0.3451144929032387
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.median_throw_30mph
  set: ci
  value: 17.773161185153647
  band: 0.4652720350901376
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.median_throw_40mph
  set: ci
  value: 22.337900514131913
  band: 2.2059126575308334
  unit: m
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.members_below_searle_min
  set: ci
  value: 3.0
  band: 2.110038223950614
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: e9.s4.ci.members_below_searle_min_from_launch
  set: ci
  value: 0.0
  band: 1.0e-12
  unit: runs
  commit: d31a78b
  reason: "E9 on subject test_dummy, the 140-run CI subset: no member below Searle's minimum from its launch point and height (tests/e9_plausibility.rs's bound); a count of 0 has no bootstrap spread, so one member below fails"
- id: e9.s4.ci.worst_health
  set: ci
  value: 6.9682011617490796
  band: 1.0788157659935573
  unit: mm
  commit: d31a78b
  reason: "E9 on subject test_dummy (no shoulder girdle: the staged tests' plastic dummy, docs/subjects.md), the 140-run CI subset; bootstrap band over members"
- id: side_on.sedan-40kmh.head_contact_time
  set: ci
  value: 0.171
  band: 0.0008875322911529453
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh.head_wad
  set: ci
  value: 2.0667260926196693
  band: 0.0026047829412425
  unit: m
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh.head_speed_ratio
  set: ci
  value: 0.3554430013388809
  band: 0.0029503433694825407
  unit: '1'
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh.elbow_lead
  set: ci
  value: 0.06
  band: 0.0008875322911529449
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh.shoulder_lead
  set: ci
  value: -.inf
  band: 0.0
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh.members_without_head_contact
  set: ci
  value: 0.0
  band: 1e-12
  unit: runs
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-lateral-knees.head_contact_time
  set: ci
  value: 0.14100000000000001
  band: 1.41e-7
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-lateral-knees.head_wad
  set: ci
  value: 1.878774925661724
  band: 0.002017931336290039
  unit: m
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-lateral-knees.head_speed_ratio
  set: ci
  value: 0.6984062968481244
  band: 0.05014554827475598
  unit: '1'
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-lateral-knees.elbow_lead
  set: ci
  value: 0.053000000000000005
  band: 0.00018587022002856512
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-lateral-knees.shoulder_lead
  set: ci
  value: -.inf
  band: 0.0
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-lateral-knees.members_without_head_contact
  set: ci
  value: 0.0
  band: 1e-12
  unit: runs
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-literature-joints.head_contact_time
  set: ci
  value: 0.14300000000000002
  band: 0.0004154975222005228
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-literature-joints.head_wad
  set: ci
  value: 1.894235965266915
  band: 0.002551168207585492
  unit: m
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-literature-joints.head_speed_ratio
  set: ci
  value: 0.6970770568458904
  band: 0.021521763031582836
  unit: '1'
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-literature-joints.elbow_lead
  set: ci
  value: 0.05500000000000001
  band: 0.00041549752220052243
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-literature-joints.shoulder_lead
  set: ci
  value: -.inf
  band: 0.0
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-literature-joints.members_without_head_contact
  set: ci
  value: 0.0
  band: 1e-12
  unit: runs
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.suv-40kmh.head_contact_time
  set: ci
  value: 0.11765888944054169
  band: 0.0005119427967416584
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.suv-40kmh.head_wad
  set: ci
  value: 1.6704542667611348
  band: 0.002990671227376702
  unit: m
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.suv-40kmh.head_speed_ratio
  set: ci
  value: 0.36339712586275463
  band: 0.001995034422922127
  unit: '1'
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.suv-40kmh.elbow_lead
  set: ci
  value: 0.07500000000000001
  band: 0.000511942796741665
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.suv-40kmh.shoulder_lead
  set: ci
  value: -.inf
  band: 0.0
  unit: s
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.suv-40kmh.members_without_head_contact
  set: ci
  value: 0.0
  band: 1e-12
  unit: runs
  commit: c69f579
  reason: "the side-on cadaver-test file on subject human, as at c69f579 (the subject field changes nothing for it); bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble.head_contact_time
  set: ci
  value: 0.1688355466398722
  band: 0.0028754501917830637
  unit: s
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), rigid front, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble.head_wad
  set: ci
  value: 2.15242837271406
  band: 0.06015857516775237
  unit: m
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), rigid front, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble.head_speed_ratio
  set: ci
  value: 0.564802369266987
  band: 0.07628576405621534
  unit: '1'
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), rigid front, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble.elbow_lead
  set: ci
  value: 0.055999999999999994
  band: 0.006795438907807853
  unit: s
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), rigid front, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble.shoulder_lead
  set: ci
  value: -.inf
  band: 0.0
  unit: s
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), rigid front, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble.members_without_head_contact
  set: ci
  value: 0.0
  band: 1e-12
  unit: runs
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), rigid front, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble.propped_share
  set: ci
  value: 0.075
  band: 0.08597614195184972
  unit: '1'
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), rigid front, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble-zones.head_contact_time
  set: ci
  value: 0.15186098994687974
  band: 0.004265445267226234
  unit: s
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), compliant front zones on, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble-zones.head_wad
  set: ci
  value: 1.9674807151863432
  band: 0.042569825142244076
  unit: m
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), compliant front zones on, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble-zones.head_speed_ratio
  set: ci
  value: 0.5771122169350266
  band: 0.08670281920305056
  unit: '1'
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), compliant front zones on, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble-zones.elbow_lead
  set: ci
  value: 0.0545
  band: 0.005086745017628839
  unit: s
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), compliant front zones on, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble-zones.shoulder_lead
  set: ci
  value: 0.007000000000000006
  band: 0.015688151745886957
  unit: s
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), compliant front zones on, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble-zones.members_without_head_contact
  set: ci
  value: 0.0
  band: 1e-12
  unit: runs
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), compliant front zones on, new in issue 26 item 3; bootstrap band over members"
- id: side_on.sedan-40kmh-gait-ensemble-zones.propped_share
  set: ci
  value: 0.025
  band: 0.047117942469006115
  unit: '1'
  commit: 0e6a21d
  reason: "the gait ensemble (lead leg, stride, arms sampled within normal gait: docs/head-strike.md), compliant front zones on, new in issue 26 item 3; bootstrap band over members"
- id: e9.s1.full.fit_a
  set: full
  value: 4.537829060435547
  band: 0.17855615860918944
  unit: mph/√ft
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.fit_b
  set: full
  value: -2.2453831482143443
  band: 1.001846405611468
  unit: mph
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.fit_r2
  set: full
  value: 0.9437446646987904
  band: 0.020960861546741472
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.spearman
  set: full
  value: 0.9705645161290323
  band: 0.01862208422266336
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.median_throw_20mph
  set: full
  value: 6.752416509686041
  band: 0.024182408948196874
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.median_throw_30mph
  set: full
  value: 16.77019456275383
  band: 0.2844569872718838
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.median_throw_40mph
  set: full
  value: 25.120408059262488
  band: 1.1395251921272536
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.members_below_searle_min
  set: full
  value: 2.0
  band: 2.6102041738426762
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.members_below_searle_min_from_launch
  set: full
  value: 1.0
  band: 1.963588142141779
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s1.full.worst_health
  set: full
  value: 3.819834225657894
  band: 0.33350688837997206
  unit: mm
  commit: cb3d23e
  reason: "moved with integrator.phases adaptive the default: the free phase's 4 PGS let a joint gap reach 3.82 mm (fixed 3.38); the 2 mm bumper chaos control at fixed settings gives 3.44 mm (docs/performance.md)"
- id: e9.s2.full.fit_a
  set: full
  value: 4.997957860145159
  band: 0.20973267776651788
  unit: mph/√ft
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.fit_b
  set: full
  value: -5.440947474947151
  band: 1.3202437298784129
  unit: mph
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.fit_r2
  set: full
  value: 0.9257281228298918
  band: 0.022898230524599272
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.spearman
  set: full
  value: 0.9766129032258064
  band: 0.010010540802795731
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.median_throw_20mph
  set: full
  value: 7.359228593269593
  band: 0.364144787723613
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.median_throw_30mph
  set: full
  value: 17.58733031313933
  band: 0.44999500421323346
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.median_throw_40mph
  set: full
  value: 19.148042883465685
  band: 1.472981732690691
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.members_below_searle_min
  set: full
  value: 5.0
  band: 3.8012957325405714
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.members_below_searle_min_from_launch
  set: full
  value: 0.0
  band: 1e-12
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s2.full.worst_health
  set: full
  value: 6.675721638574869
  band: 0.21003569834889915
  unit: mm
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.fit_a
  set: full
  value: 4.458292803891576
  band: 0.09742624131860628
  unit: mph/√ft
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.fit_b
  set: full
  value: -1.8389393249332926
  band: 0.56247727431614
  unit: mph
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.fit_r2
  set: full
  value: 0.9542445333755439
  band: 0.018102593651525056
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.spearman
  set: full
  value: 0.978225806451613
  band: 0.014255439465095242
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.median_throw_20mph
  set: full
  value: 6.732093079645837
  band: 0.022168036591719346
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.median_throw_30mph
  set: full
  value: 16.97870989728669
  band: 0.3487489752132119
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.median_throw_40mph
  set: full
  value: 25.59439926843669
  band: 1.9703013792331772
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.members_below_searle_min
  set: full
  value: 0.0
  band: 1e-12
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.members_below_searle_min_from_launch
  set: full
  value: 0.0
  band: 1e-12
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s3.full.worst_health
  set: full
  value: 4.766595261442647
  band: 1.2182956370532259
  unit: mm
  commit: cb3d23e
  reason: "moved with integrator.phases adaptive the default: 43 mph m03's head-to-ground strike solved at the free phase's 4 PGS, its joint gap 3.39 -> 4.77 mm; the 2 mm bumper chaos control at fixed settings gives 6.78 mm (docs/performance.md)"
- id: e9.s4.full.fit_a
  set: full
  value: 4.9019335941804645
  band: 0.236632691812994
  unit: mph/√ft
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.fit_b
  set: full
  value: -5.193405812160634
  band: 1.5075954245668066
  unit: mph
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.fit_r2
  set: full
  value: 0.9529326402963905
  band: 0.011952009416298454
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.spearman
  set: full
  value: 0.9875
  band: 0.00609001318816175
  unit: '1'
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.median_throw_20mph
  set: full
  value: 7.4528431555983135
  band: 0.386261585028085
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.median_throw_30mph
  set: full
  value: 17.761234750056687
  band: 0.20062137995814958
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.median_throw_40mph
  set: full
  value: 22.589470833072426
  band: 1.048290072668164
  unit: m
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.members_below_searle_min
  set: full
  value: 8.0
  band: 3.8030799472831376
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.members_below_searle_min_from_launch
  set: full
  value: 0.0
  band: 1e-12
  unit: runs
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: e9.s4.full.worst_health
  set: full
  value: 6.9682011617490796
  band: 0.455001266461523
  unit: mm
  commit: d31a78b
  reason: "E9's full sweep (1240 runs) on subject test_dummy (no shoulder girdle, docs/subjects.md): 4c104e4's figures to the digit; bootstrap band over members"
- id: estimate.puck.coverage_68
  set: full
  value: 0.675
  band: 0.1475127113166862
  unit: '1'
  commit: bf73ae5
  reason: "the estimate's puck calibration (40 truths from the prior, tests/common/calibration.rs), at c69f579's inference; band: twice the binomial sd of a 68 % coverage over 40 truths"
- id: estimate.puck.coverage_90
  set: full
  value: 0.85
  band: 0.09486832980505137
  unit: '1'
  commit: bf73ae5
  reason: "the estimate's puck calibration (40 truths from the prior, tests/common/calibration.rs), at c69f579's inference; band: twice the binomial sd of a 90 % coverage over 40 truths"
- id: estimate.puck.coverage_95
  set: full
  value: 0.925
  band: 0.06892024376045114
  unit: '1'
  commit: bf73ae5
  reason: "the estimate's puck calibration (40 truths from the prior, tests/common/calibration.rs), at c69f579's inference; band: twice the binomial sd of a 95 % coverage over 40 truths"
