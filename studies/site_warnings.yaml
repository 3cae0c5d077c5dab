title: "A site's wind-warning table beside four operating rules, and the hours a year each costs"
thesis_section: "9.2 (point 4: reliability from many wind samples), 8.6.3 (the practical method), 4.3"
analysis: site_warnings
quick: false   # the site's sweep is 21 280 points (about 9 minutes on 2 cores): `make studies-all`
purpose: |
  What a road operator acts on, from the vehicles' dynamics on the site: `cw warnings
  configs/sites/thesis_bridge.yaml` runs seven classes (car, van, the thesis lorry laden and
  empty, the articulated lorry laden and empty, a coach; each with its own coefficient sets,
  tyres and preview driver) past a tower of
  the thesis's bridge by the practical method of 8.6.3, at the deck's 50 m, in winds from 8
  sectors, 7 anemometer means and 20 turbulent realisations each, at each class's legal and
  advisory speeds (the site file). The accident (overturning, a course deviation in the tower's
  window, or the vehicle lost before it: off its lane, over, or its tyres at their grip) has a
  lognormal fragility per class, sector and speed; a speed is acceptable while the probability
  of an accident per crossing stays below 1e-3, read on the fitted curve or on its upper 95 %
  profile-likelihood bound (the site's cautious reading). The anemometer is the WMO's 10 m mast
  over open land; its means reach the deck by the exposure factor and the log profile (x 1.272),
  its 3-s gusts are the means times G(3 s, 10 min) = 1.40. Beside cw's table four published
  rules applied to the same anemometer and the same example climate: the hours a year each
  restricts and closes the bridge to each class, and cw's accident probability per crossing at
  each rule's closure wind.
config:
  # = configs/site_tower.yaml (the site's case); the site file replaces the vehicle, its
  # coefficient sets, the wind's speed, direction and reference height
  seed: 20261225
  simulation: {time_step: 0.002, distance: 290.0, stop_after_window: true, max_lateral_offset: 2.0, start: steady_course}
  vehicle: {source: two_axle_lorry, speed: 80 km/h}
  driver: {model: preview, reaction_time: 0.25}
  road: {kind: plane, roughness_class: B, length: 409.6}
  wind: {from_side: right, mean_speed: 15.0, gust: null, height: 50.0, turbulence: {}}
  aerodynamics: {vehicle: deck}
  towers: {positions: [250.0], width: 10.0, shielding: thesis_tower, window_widths: 3.0}
  assessment: {window: towers}
thesis:
  site: ../configs/sites/thesis_bridge.yaml
  # where the rules' anemometers stand: on their bridges at the deck ("their own wind meter on
  # the bridge", Mackinac; "dedicated monitoring equipment on the bridge", Severn), so their
  # thresholds are winds at the deck's height, carried to the site's 10 m mast by the exposure
  # and the profile; `mast` would read them at the site's mast
  rules_at: deck
  # the classes each rule's words name ("high-sided" / "high-profile"; "wind-sensitive": vans,
  # empty lorries, buses in the Danish rule)
  high_sided: [van, two_axle_lorry, empty_box_lorry, articulated_laden, articulated_empty, coach]
  wind_sensitive: [van, empty_box_lorry, articulated_empty, coach]
  rules:
    uk_gust:
      # as the issue quotes it for one UK suspension bridge: gusts above 30 kn six times in ten
      # minutes: 40 mph signs; 35 kn: leeward lane closed; 40 kn: closed to high-sided vehicles.
      # The Severn Bridge's published protocol (severnbridge.co.uk, "High Winds Filtering
      # System", 2007) closes it to vehicles over 2.1 m at 40 kn and to all at 60 kn; National
      # Highways (nationalworld.com, 2024-02-21) now closes it to all at 40 kn (46 mph)
      signs_kn: 30
      leeward_lane_kn: 35
      closed_high_sided_kn: 40
    us_sustained:
      # Mackinac Bridge Authority, "What wind conditions result in high wind warnings, escorts,
      # partial closures, and full closures?" (mackinacbridge.org, 2023-02-14): sustained winds
      # from any direction, not gusts: 20-35 mph high-profile vehicles at most 20 mph; 35-50 mph
      # escorted (under 20 mph); 50-65 mph closed to high-profile vehicles; 65 mph and above
      # closed to all
      advisory_mph: 20
      escort_mph: 35
      closed_high_profile_mph: 50
      closed_all_mph: 65
    danish_mean:
      # Storebælt (Great Belt) bridge, Sund & Bælt as quoted in thelocal.dk 2023-02-03 and
      # Ritzau 2020 (docs/research/driver_and_tyre_sources.md): wind-sensitive vehicles banned
      # above a mean of 15 m/s; all traffic closed at 25 m/s
      ban_wind_sensitive: 15.0
      closed_all: 25.0
    calculator:
      # TxDOT / Houston TranStar Wind Warning Calculator (traffic.houstontranstar.org/windwarning,
      # "Documentation of Active Warning Device for High Winds on Area Bridges"): the bridge's
      # bearing, the wind's speed and direction give the crosswind component; the sign shows an
      # advisory truck speed from wind-tunnel overturning curves (empty trucks, 90 deg, no driver
      # or suspension) with a 2:1 safety factor on the overturning moment ("critical wind speeds
      # approximately 30 percent lower"), the Luton van's curve the basis
      moment_factor: 2.0
discussion: |
  The thesis recommends reliability analyses from many wind samples (9.2, point 4) but gives no
  site, climate or warning table: the findings above check the table's own sense (the
  no-strong-wind baseline, the wind along the road, the two readings, the empty against the
  laden lorry, statics), not thesis statements. The climate is an example (docs/assumptions.md
  "The example site"); every hour scales with it.

  The rules are read as winds on their bridges' own anemometers at the deck (50 m), carried to
  the site's 10 m mast by the exposure and the log profile (x 1/1.275); the UK rule's 3-s gusts
  by G(3 s, 10 min) = 1.35 at the deck, the US 2-min sustained winds by G(2 min, 10 min) = 1.11.
  Read at the mast instead (`rules_at: mast`) every rule's wind would sit 27 % higher.

  Where cw and a rule agree. The laden lorry: cw's cautious table slows it to 60 km/h from
  9.7 m/s and closes it from 12.2 m/s across the road; the UK rule's closure of high-sided
  vehicles (a 40 kn gust at the deck, 11.9 m/s at the mast) is where cw's fitted fragility gives
  an accident in 1 % of crossings at 80 km/h (0.4 % at 60 km/h). The UK rule's 40 mph signs
  from 9.0 m/s sit by cw's advisory starts for the van, the lorries and the coach (6.7-9.7
  m/s).

  Where cw is less strict than a rule, and what the rule protects against that cw does not
  model. The coach: the UK and Danish rules close it (high-sided; wind-sensitive) from 11.8-11.9
  m/s, where cw gives 2-3 % per crossing at 100 km/h and next to nothing at 60 km/h; cw slows it
  from 8.6 m/s and closes it only at 15.3 m/s, 37 h a year against the UK rule's 449 h. The
  rules cover double-deck buses (the Forth, Tay and Queensferry rules close them first), empty
  and part-empty coaches and standing passengers; cw's coach is one single-deck 10.3 t vehicle.
  The laden lorry on the fitted curve (closed at 15.6 m/s, 23 h a year; the UK rule 449 h):
  the rule covers part loads, curtain-siders and light high-sided vans that cw's two box lorries
  (7.5 t laden, 4.5 t empty) do not stand for. Common to every class: cw has no lateral (v)
  turbulence, no deck motion in the practical method, no other vehicles, a dry road (the
  presets' grip), the sector's centre for the whole sector and one driver model per class; the
  rules also close lanes (the UK's leeward lane) for parapets and debris, which cw does not
  model at all.

  Where cw is stricter. The car: cw closes it from 11.1 m/s at the mast (a 14 m/s mean at the
  deck) and slows it from 8.4; no rule restricts cars below a 65 mph sustained wind (Mackinac),
  25 m/s (Storebælt) or a 60 kn gust (Severn), 2-3 h a year here against cw's 339. cw's car is
  lost by its rear tyres reaching their grip at about an 18 m/s deck mean in the turbulence at
  110 km/h: its coefficient set is derived from the lorry's (part 12: no measured car set could
  be read), with a lift coefficient of 1.2 at 35 deg of yaw that unloads the rear axle (a
  steady rear tyre demand of 0.74 of mu N at a 22 m/s deck wind, vehicle/steady_wind.py). The
  operating experience says cars cross safely far above that; cw's car verdict measures the
  derived set and should not be used until a measured set is given (`aerodynamics.vehicle`).
  The van is in the same position (closed from 9.7 m/s; the Danish ban at 11.8 is where cw's
  fitted van has an accident in 32 % of crossings at 100 km/h). The empty box lorry: cw closes
  it from 9.3 m/s (cautious; 12.7 fitted); at the UK and Danish closures cw's empty lorry has
  an accident in nearly every crossing at 80 km/h and in 40-45 % at 60 km/h: cw says it should
  go earlier. The calculator is the least strict of the four: a static rolling-moment balance
  with a 2:1 factor leaves out the turbulence's peaks, the driver, the lane and the tyres' grip,
  and cw's dynamic closures lie at 0.4-0.75 of the static rollover winds (the hand-estimate
  table): at its closure winds every class of cw has an accident in nearly every crossing.

  The articulated lorries (part 18, docs/articulated.md; studies/articulated_lorry.md). The
  laden combination (40.6 t) is the least restricted class: cw slows it from 9.7 m/s and closes
  it from 15.0 m/s (cautious; 25.2 fitted), 29 h a year, where the UK rule closes it with every
  high-sided vehicle from 11.9 m/s (449 h): there cw's fitted fragility gives it 7e-5 accidents
  per crossing at 80 km/h, and 0.0017 at the Mackinac closure (15.7 m/s). The empty one (13.6
  t) is the most restricted: cw closes it from 7.7 m/s (cautious; 9.1 fitted), 1526 h a year,
  before the empty box lorry (9.3 m/s, 1031 h); at the UK and Danish closures (11.8-11.9 m/s)
  cw's empty combination has an accident in 57 % and 53 % of crossings at 80 km/h (41 % and 38 %
  at 60): its trailer is blown over (LTR past 0.9) or off its lane, and for it those rules are
  late. One class "high-sided vehicles" spans 30 m/s of first-accident wind between the two
  load states of the same combination (studies/articulated_lorry.md): a rule that knew the
  load (the Danish rule's "empty lorries") would close the empty combination at 11.8 m/s and
  keep the laden one to 19.6. The calculator takes each combination as one rigid body (its
  whole weight against both units' rolling moments; the trailer alone would be far stricter)
  and is the least strict again. The combinations' coefficient sets are derived from the
  thesis's lorry tables by area, and the tower's shielding ratios are the thesis lorry's.

  The readings. With 20 realisations per point the cautious reading (the upper 95 % bound of
  the probability reaching 1e-3) sits 1.1-3.4 m/s below the fitted curve's thresholds (10 m/s
  for the laden combination, whose curve is fitted to few accidents within the tested winds)
  and multiplies the closed hours by 1.7 to 7 (the laden lorry's 23 -> 157 h a year; the laden
  combination's 0 -> 29 h): the realisations buy hours.
  The accidents a year of unrestricted traffic (10^3-10^5; 4 for the laden combination) are what the model says every class
  at its legal speed in every wind would meet: the hours above each closure (up to 4 % of the
  year) times the crossings then, each with an accident probability near 1. They are the
  model's statement, not a forecast (traffic slows and stops by itself), and show why the
  accidents a year with the table in force (0.006-0.08) are the number to read. Winds along the
  road above 8-23 m/s (by the speed) lie outside the coefficient tables' 0-90 deg of yaw for
  the backward lanes' tail wind: the table says so and counts those hours as not
  assessed (117-805 h a year), never as safe.
