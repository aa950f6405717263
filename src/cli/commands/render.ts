import type { Command } from '../command.js';
export const runRender: Command = async () => 3;
