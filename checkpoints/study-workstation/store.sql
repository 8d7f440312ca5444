CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE runs(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, seed INTEGER NOT NULL,
  generations_target INTEGER NOT NULL, status TEXT NOT NULL,
  PRIMARY KEY(env, repeat));
CREATE TABLE individuals(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, birth INTEGER NOT NULL,
  generation INTEGER NOT NULL, idx INTEGER NOT NULL,
  parent_a INTEGER, parent_b INTEGER, operators TEXT NOT NULL, genome TEXT NOT NULL,
  status TEXT NOT NULL, reject_kind TEXT NOT NULL, reject_reason TEXT NOT NULL,
  fitness REAL, torque_mean_nm REAL, env_torque_mean_nm REAL, occupancy_percent REAL,
  voxel_count INTEGER NOT NULL, record TEXT NOT NULL, from_cache INTEGER NOT NULL,
  time_shape_s REAL, time_fea_s REAL, time_sim_s REAL, time_cpu_s REAL,
  PRIMARY KEY(env, repeat, birth));
CREATE TABLE population(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, generation INTEGER NOT NULL,
  rank INTEGER NOT NULL, birth INTEGER NOT NULL,
  PRIMARY KEY(env, repeat, generation, rank));
CREATE TABLE generations(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, generation INTEGER NOT NULL,
  n_valid INTEGER NOT NULL, n_rejected INTEGER NOT NULL,
  best REAL, mean REAL, worst REAL, stddev REAL, best_birth INTEGER,
  best_voxels INTEGER, mean_voxels REAL, evaluations INTEGER NOT NULL, cache_hits INTEGER NOT NULL,
  wall_s REAL,
  PRIMARY KEY(env, repeat, generation));
CREATE TABLE pending(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, generation INTEGER NOT NULL,
  genome TEXT NOT NULL, record TEXT NOT NULL, time_shape_s REAL, time_fea_s REAL, time_sim_s REAL, time_cpu_s REAL,
  PRIMARY KEY(env, repeat, generation, genome));
CREATE TABLE cross_evaluations(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, birth INTEGER NOT NULL,
  target_env TEXT NOT NULL, target_config_hash TEXT NOT NULL,
  genome TEXT NOT NULL, status TEXT NOT NULL, reject_kind TEXT NOT NULL,
  fitness REAL, record TEXT NOT NULL,
  PRIMARY KEY(env, repeat, birth, target_env, target_config_hash));
INSERT INTO meta VALUES('config_toml',replace('# The exact configuration of this run, written by tarsus.\n\n[provenance]\ntarsus_version = ''0.1.0''\ngenome_format = 1\nstore_schema = 1\n\n[run]\nseed = 1\nenv = ''soil''\nthreads = 0\n\n[ga]\npopulation = 20\nchildren = 20\ngenerations = 15\ntournament_size = 4\ncrossover_probability = 1.0\ncoordinate_mutation_probability = 1.0\nmutation_sigma_fraction = 0.1\np_thickness = 0.2\np_control_point = 0.2\np_spline = 0.1\n\n[genome]\nmin_splines = 5\nmax_splines = 10\nmin_control_points = 3\nmax_control_points = 8\nmin_thickness = 1\nmax_thickness = 3\nx_max = 16.0\ny_max = 32.0\nz_max = 16.0\n\n[output]\ndir = ''runs/study-workstation''\nlegs = ''best''\nlegs_format = ''stl''\n\n[experiment]\nrepeats = 5\nenvironments = [''soil'', ''gravel'', ''fluid'']\n\n[env]\n\n[gait]\n\n[robot]\n','\n',char(10)));
INSERT INTO meta VALUES('kind','experiment');
INSERT INTO meta VALUES('store_schema','1');
INSERT INTO runs VALUES('fluid',0,1,15,'done');
INSERT INTO runs VALUES('fluid',1,2,15,'done');
INSERT INTO runs VALUES('fluid',2,3,15,'done');
INSERT INTO runs VALUES('fluid',3,4,15,'done');
INSERT INTO runs VALUES('fluid',4,5,15,'done');
INSERT INTO runs VALUES('gravel',0,1,15,'done');
INSERT INTO runs VALUES('gravel',1,2,15,'done');
INSERT INTO runs VALUES('gravel',2,3,15,'done');
INSERT INTO runs VALUES('gravel',3,4,15,'done');
INSERT INTO runs VALUES('gravel',4,5,15,'done');
INSERT INTO runs VALUES('soil',0,1,15,'done');
INSERT INTO runs VALUES('soil',1,2,15,'done');
INSERT INTO runs VALUES('soil',2,3,15,'done');
INSERT INTO runs VALUES('soil',3,4,15,'done');
INSERT INTO runs VALUES('soil',4,5,15,'done');
