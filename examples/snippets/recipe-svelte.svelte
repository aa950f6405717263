<!-- Recipe: a Svelte 5 component; its Tween follows `on`, pathAt turns the tween into the path's d. -->
<svelte:options namespace="svg" />

<script lang="ts">
  import { cubicInOut } from 'svelte/easing';
  import { Tween } from 'svelte/motion';
  import { pathAt, type BlendDocument } from 'shapeblend/player';

  let { doc, on = false }: { doc: BlendDocument; on?: boolean } = $props();

  // Exported so that a parent can read or steer it through bind:this.
  export const progress = Tween.of(() => (on ? 1 : 0), { duration: 600, easing: cubicInOut });
</script>

<path d={pathAt(doc, progress.current)} fill="currentColor" fill-rule={doc.fillRule} />
