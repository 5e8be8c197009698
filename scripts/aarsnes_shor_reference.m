% The reference numbers of docs/data/aarsnes_shor_well_b.csv: runs the authors' torsional
% model (Aarsnes & Shor 2018; their MIT-licensed parameters_WellB.m and torsionalWaveStep.m,
% called unmodified from the folder AS_CODE) the way their MAIN.m drives it: static
% friction 0.3, ratio 0.65, band 1.5 rad/s, MD 2500 m, 0.01 s steps, the set point filtered
% towards 40 rpm (a first-order filter with a 1 s time constant, explicit at 0.01 s), their
% PI loop (38 kN.m.s/rad, 100 kN.m/rad) held over each 0.01 s step. Written for GNU Octave
% (scripts/aarsnes_shor_reference.sh runs it); this file is ours, none of theirs.
%
% Environment: AS_CODE (their repository), AS_OUT (CSV to write), AS_CELLS (0 = theirs,
% 1000; otherwise their friction profile interpolated onto that many cells), AS_KT_RATE
% (empty = their k_t; otherwise k_t chosen so that their viscous term damps at this rate
% [1/s] whatever the cells: their code applies 2 k_t dt_inner per second).
1;

function out = run_well_b(cells, kt_rate)
  p = parameters_WellB(2500, 0.3, 0.65, 1.5);
  if cells > 0 && cells != p.Pp + p.Pc
    xp0 = p.xp; xc0 = p.xc; P0 = p.P_thresProfile; C0 = p.C_thresProfile;
    p.Pp = round(cells * p.Lp / (p.Lp + p.Lc)); p.Pc = cells - p.Pp;
    p.xp = linspace(0, p.Lp, p.Pp).'; p.xc = p.Lp + linspace(0, p.Lc, p.Pc).';
    p.P_thresProfile = interp1(xp0, P0, p.xp); p.C_thresProfile = interp1(xc0, C0, p.xc);
  end
  p.dt = 0.01;
  if !isempty(kt_rate)
    inner = p.dt / ceil(p.dt / min(p.Lp / p.Pp, p.Lc / p.Pc) * p.c_t / 0.99);
    p.kt = kt_rate / (2 * inner);
  end
  target = 40 / 60 * 2 * pi;
  steps = round(60 / p.dt) + 1;
  cells = p.Pp + p.Pc;
  x = zeros(2 * cells + 1, 1);
  u.wb = 0;
  set_point = 0; integral = 0;
  out = zeros(steps, 5);
  for k = 1:steps
    set_point = set_point + (target - set_point) * p.dt;
    top = x(2 * cells + 1);
    u.tau_Motor = 38e3 * (set_point - top) + 100e3 * integral;
    integral = integral + p.dt * (set_point - top);
    x = torsionalWaveStep(p, x, u);
    x = x(:);
    % time, the motor torque held over the step that starts then, and after the step the
    % top-drive speed, the bit speed (the last BHA cell) and the torque of the top cell.
    out(k, :) = [(k - 1) * p.dt, u.tau_Motor, x(2 * cells + 1), x(2 * cells), ...
                 x(1) * p.Jp * p.Gp];
  end
end

addpath(getenv('AS_CODE'));
cells = str2num(getenv('AS_CELLS'));
if isempty(cells)
  cells = 0;
end
out = run_well_b(cells, str2num(getenv('AS_KT_RATE')));
f = fopen(getenv('AS_OUT'), 'w');
fprintf(f, '# Aarsnes & Shor (2018) well B from the authors'' code (see docs/data/README.md).\n');
fprintf(f, '# time [s]; motor_torque [N.m] over the 0.01 s step from that time; top_drive_speed,\n');
fprintf(f, '# bit_speed [rad/s] and top_torque [N.m] (torque of the top cell) at its end.\n');
fprintf(f, 'time,motor_torque,top_drive_speed,bit_speed,top_torque\n');
fprintf(f, '%.2f,%.1f,%.5f,%.5f,%.1f\n', out.');
fclose(f);
