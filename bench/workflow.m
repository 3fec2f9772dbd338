% workflow.m - the paper's workflow written the conventional way in Octave.
%
% Tamer et al.'s method as a control engineer would script it with Octave's
% control package: the plant is an ss model with its displacement and
% velocity outputs (velocity = C A x + C B f), every device and every seat
% (with or without its occupant) is an ss block from port displacement and
% velocity to port force, and for every configuration and every seating
% distribution the coupled system is assembled with connect() (named
% signals; the blocks' forces act on the plant with a minus sign, summed
% per channel) and evaluated with freqresp() at the load harmonics.  Each
% occupied seat is then rated per ISO 2631-1 (x, y from the floor, z at the
% seat surface; Wd, Wd, Wk, k = 1), and the performance index
% PI = sqrt(sum a_v^2) / n_occupied (paper Eq. 16) is kept per distribution.
%
% Usage: octave-cli --no-gui --norc --quiet workflow.m SETUP.m OUT.csv [NP]
%   SETUP.m (written by workflow.py) defines plant_mat, net (struct of the
%   networks' MAT-files from `rideq compile -o`), configs (names and device
%   lists: network, ports, channels), seats (name, floor, crew), harmonics
%   (frequency_hz, inputs, amplitude as complex peak values).
%   NP (optional): comma-separated passenger counts; only the seating
%   distributions with that many passengers are evaluated (a documented
%   subset when the whole enumeration would take too long), all by default.
% Writes OUT.csv: configuration, mask (bit i = passenger i seated), n_p, pi;
% prints the wall time of the loop over cases (after loading) on stdout.
pkg load control
args = argv ();
source (args{1});
out_csv = args{2};
np_keep = [];
if (numel (args) >= 3 && ! isempty (args{3}))
  np_keep = str2double (strsplit (args{3}, ","));
endif

% ISO 2631-1 Annex A (ISO 8041-1 Table 3): |Hh Hl Ht Hs| at f (Hz).
function g = iso_weight (name, f)
  s = 2i * pi * f;
  switch (name)
    case "Wk"
      p = [0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91];
    case "Wd"
      p = [0.4, 100, 2.0, 2.0, 0.63, Inf, 1, Inf, 1];
    otherwise
      error ("iso_weight: %s", name);
  endswitch
  w = 2 * pi * p;
  q = 1 / sqrt (2);
  H = s.^2 ./ (s.^2 + w(1) / q * s + w(1)^2) .* w(2)^2 ./ (s.^2 + w(2) / q * s + w(2)^2);
  H = H .* (1 + s / w(3)) ./ (1 + s / (p(5) * w(4)) + (s / w(4)).^2);
  if (isfinite (w(6)))
    H = H .* (s.^2 + w(6) / p(7) * s + w(6)^2) ./ (s.^2 + w(8) / p(9) * s + w(8)^2);
  endif
  g = abs (H);
endfunction

% An ss block of a compiled network: inputs port displacement/velocity named
% after the plant channels they read, force outputs negated (the force on the
% plant is minus the force the plant applies to the network) and named after
% the plant input they drive; 'keep' maps other outputs to signal names.
function K = block (d, ports, chans, keep)
  inn = cell (numel (d.inputs), 1);
  for k = 1:numel (d.inputs)
    [port, qty] = split_last (d.inputs{k});
    c = chans{strcmp (ports, port)};
    switch (qty)
      case "displacement"
        inn{k} = ["d:", c];
      case "velocity"
        inn{k} = ["v:", c];
      otherwise
        error ("block: input %s needs the plant's %s", d.inputs{k}, qty);
    endswitch
  endfor
  rows = [];
  outn = {};
  sgn = [];
  for k = 1:numel (d.outputs)
    [port, qty] = split_last (d.outputs{k});
    if (strcmp (qty, "force"))
      rows(end+1) = k;
      outn{end+1} = ["f:", chans{strcmp (ports, port)}];
      sgn(end+1) = -1;
    elseif (isfield (keep, d.outputs{k}))
      rows(end+1) = k;
      outn{end+1} = keep.(d.outputs{k});
      sgn(end+1) = 1;
    endif
  endfor
  K = ss (d.A, d.B, diag (sgn) * d.C(rows, :), diag (sgn) * d.D(rows, :), ...
          "inname", inn, "outname", outn);
endfunction

function [a, b] = split_last (s)
  k = find (s == ".", 1, "last");
  a = s(1:k-1);
  b = s(k+1:end);
endfunction

% ---- load everything (not timed) ----
P = load (plant_mat);
in_names = cellstr (P.inputs);
out_names = cellstr (P.outputs);
p = numel (out_names);
m = numel (in_names);
G = ss (P.A, P.B, [P.C; P.C * P.A], [zeros(p, m); P.C * P.B], ...
        "inname", strcat ("f:", in_names), ...
        "outname", [strcat("d:", out_names); strcat("v:", out_names)]);
nets = struct ();
for fn = fieldnames (net)'
  nets.(fn{1}) = load (net.(fn{1}));
endfor
ns = numel (seats);
empty_blk = cell (ns, 1);
occ_blk = cell (ns, 1);
for s = 1:ns
  ch = {[seats(s).floor, ".z"]};
  empty_blk{s} = block (nets.seat_empty, {"floor"}, ch, struct ());
  occ_blk{s} = block (nets.seat_occupied, {"floor"}, ch, struct ("surface", ["z:", seats(s).name]));
endfor
dev_blk = cell (numel (configs), 1);
for c = 1:numel (configs)
  dev_blk{c} = {};
  for k = 1:numel (configs(c).devices)
    dv = configs(c).devices{k};
    dev_blk{c}{end+1} = block (nets.(dv.network), dv.ports, dv.channels, struct ());
  endfor
endfor
passengers = find (! [seats.crew]);
npass = numel (passengers);
wh = 2 * pi * [harmonics.frequency_hz];
nh = numel (harmonics);
load_in = unique ([harmonics.inputs]);
Wd = iso_weight ("Wd", [harmonics.frequency_hz]);
Wk = iso_weight ("Wk", [harmonics.frequency_hz]);

% ---- every configuration x every seating distribution (timed) ----
masks = 0:2^npass - 1;
if (! isempty (np_keep))
  cnt = sum (dec2bin (masks, npass) == "1", 2)';
  masks = masks(ismember (cnt, np_keep));
endif
ncase = numel (configs) * numel (masks);
res_cfg = cell (ncase, 1);
res = zeros (ncase, 3);
row = 0;
t0 = tic ();
for c = 1:numel (configs)
  for mask = masks
    occ = [seats.crew];
    occ(passengers) = bitand (mask, 2.^(0:npass-1)) > 0;
    blocks = dev_blk{c};
    outs = {};
    for s = 1:ns
      if (occ(s))
        blocks{end+1} = occ_blk{s};
        f = seats(s).floor;
        outs = [outs, {["d:", f, ".x"], ["d:", f, ".y"], ["z:", seats(s).name]}];
      else
        blocks{end+1} = empty_blk{s};
      endif
    endfor
    sys = connect (G, blocks{:}, strcat ("f:", load_in), outs);
    H = freqresp (sys, wh);                        % outputs x loads x harmonics
    av2 = 0;
    for s = 1:nnz (occ)
      aw2 = zeros (1, 3);
      for h = 1:nh
        F = zeros (numel (load_in), 1);
        for k = 1:numel (harmonics(h).inputs)
          F(strcmp (load_in, harmonics(h).inputs{k})) = harmonics(h).amplitude(k);
        endfor
        r = H(3*s-2:3*s, :, h) * F;
        acc = [-wh(h)^2 * r(1), -wh(h)^2 * r(2), r(3)];
        aw2 += abs ([Wd(h), Wd(h), Wk(h)] .* acc).^2 / 2;
      endfor
      av2 += sum (aw2);
    endfor
    row += 1;
    res_cfg{row} = configs(c).name;
    res(row, :) = [mask, nnz(occ(passengers)), sqrt(av2) / nnz(occ)];
  endfor
endfor
elapsed = toc (t0);
fid = fopen ([out_csv, ".tmp"], "w");
fprintf (fid, "configuration,mask,n_p,pi\n");
for k = 1:row
  fprintf (fid, "%s,%d,%d,%.17g\n", res_cfg{k}, res(k, 1), res(k, 2), res(k, 3));
endfor
fclose (fid);
rename ([out_csv, ".tmp"], out_csv);
printf ("cases %d\nloop_s %.6f\nper_case_s %.6f\nstates %d\n", ncase, elapsed, elapsed / ncase, rows (P.A));
