# antsmc_ndo's tuned gains with the boundary layer phi x1.5 (the rest as tuned): a base that chatters less
sliding:
  phi: [0.11387, 0.284201]
